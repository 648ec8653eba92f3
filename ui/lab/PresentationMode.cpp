// SPDX-License-Identifier: MIT
#include "PresentationMode.h"

#include "LabToolBar.h"
#include "ParameterPanel.h"
#include "ParameterTuner.h"
#include "PlotPanel.h"

#include <QAction>
#include <QApplication>
#include <QBoxLayout>
#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QMenu>
#include <QScreen>
#include <QSignalBlocker>
#include <QTimer>

namespace hsmc::ui {

namespace {
constexpr double kAnimationShare = 0.40;  // of the window's width, beside the plots

QDockWidget* dock(QMainWindow* w, const char* name)
{
    return w->findChild<QDockWidget*>(QLatin1String(name));
}
}  // namespace

PresentationMode::PresentationMode(QMainWindow* window, LabToolBar* toolBar, PlotPanel* plots, ParameterPanel* params,
                                   QAction* toggle)
    : QObject(window), window_(window), toolBar_(toolBar), plots_(plots), toggle_(toggle)
{
    basePt_ = QApplication::font().pointSizeF();
    animation_ = dock(window_, "animationDock");
    if (animation_ && animation_->widget()) views_ = qobject_cast<QBoxLayout*>(animation_->widget()->layout());
    tuner_ = new ParameterTuner(params, plots_, window_);

    panels_ = new QAction(tr("Show the &panels in presentation mode"), this);
    panels_->setObjectName(QStringLiteral("actionPresentationPanels"));
    panels_->setCheckable(true);
    panels_->setShortcut(QKeySequence(Qt::Key_F6));
    panels_->setShortcutContext(Qt::WindowShortcut);
    panels_->setEnabled(false);
    panels_->setToolTip(tr("The parameters and the live metrics beside the plots, in presentation mode (F6)"));
    panels_->setStatusTip(panels_->toolTip());
    window_->addAction(panels_);
    connect(panels_, &QAction::toggled, this, &PresentationMode::showPanels);

    // In the View menu, under Presentation mode (the menu that holds the toggle).
    for (QObject* o : toggle_->associatedObjects())
        if (auto* menu = qobject_cast<QMenu*>(o)) {
            QMenu* sub = new QMenu(tr("In presentation &mode"), menu);
            sub->setObjectName(QStringLiteral("presentationMenu"));
            sub->addAction(panels_);
            sub->addSeparator();
            sub->addActions(tuner_->actions());
            const QList<QAction*> items = menu->actions();
            const qsizetype i = items.indexOf(toggle_);
            QAction* before = i >= 0 && i + 1 < items.size() ? items[i + 1] : nullptr;
            menu->insertMenu(before, sub);
        }
    window_->installEventFilter(this);
}

PresentationMode::~PresentationMode()
{
    if (!active_) return;
    QFont f = QApplication::font();  // the application outlives the window
    f.setPointSizeF(basePt_);
    QApplication::setFont(f);
}

void PresentationMode::setActive(bool on)
{
    if (on == active_) return;
    {
        const QSignalBlocker b(toggle_);
        toggle_->setChecked(on);
    }
    on ? enter() : leave();
}

QByteArray PresentationMode::normalGeometry() const
{
    return active_ ? geometry_ : window_->saveGeometry();
}

QByteArray PresentationMode::normalState() const
{
    return active_ ? state_ : window_->saveState();
}

void PresentationMode::enter()
{
    geometry_ = window_->saveGeometry();
    rect_ = window_->geometry();
    state_ = window_->saveState();
    windowState_ = window_->windowState();
    active_ = true;

    QFont f = QApplication::font();
    f.setPointSizeF(basePt_ * kFontScale);
    QApplication::setFont(f);
    plots_->setPresentation(true);
    toolBar_->setDemoOnly(true);
    for (const char* name : {"parametersDock", "metricsDock", "fuzzyDock"})
        if (QDockWidget* d = dock(window_, name)) d->hide();
    {
        const QSignalBlocker b(panels_);
        panels_->setChecked(false);
    }
    panels_->setEnabled(true);
    if (animation_) animation_->show();
    if (views_) views_->setDirection(QBoxLayout::TopToBottom);
    // Without a window manager (a kiosk X server) full screen is only a request: the screen's size
    // first (after showFullScreen a geometry would end the full-screen state).
    if (const QScreen* screen = window_->screen()) window_->setGeometry(screen->geometry());
    window_->showFullScreen();
    sizeAnimation();
    tuner_->setActive(true);
}

void PresentationMode::leave()
{
    active_ = false;
    tuner_->setActive(false);
    panels_->setEnabled(false);
    if (views_) views_->setDirection(QBoxLayout::LeftToRight);
    toolBar_->setDemoOnly(false);
    QFont f = QApplication::font();
    f.setPointSizeF(basePt_);
    QApplication::setFont(f);
    plots_->setPresentation(false);
    window_->setWindowState(windowState_);
    // A normal window gets its rectangle back exactly (restoreGeometry may shift it by the frame).
    if (windowState_ & (Qt::WindowMaximized | Qt::WindowFullScreen))
        window_->restoreGeometry(geometry_);
    else
        window_->setGeometry(rect_);
    window_->restoreState(state_);
}

void PresentationMode::showPanels(bool on)
{
    if (!active_) return;
    for (const char* name : {"parametersDock", "metricsDock"})
        if (QDockWidget* d = dock(window_, name)) d->setVisible(on);
    // With the panels back the keys belong to their fields; hidden again, to the tuning.
    tuner_->setActive(!on);
    sizeAnimation();
}

void PresentationMode::sizeAnimation()
{
    if (!active_ || !animation_) return;
    // Dock sizes stick once the window has its (full-screen) geometry: after the events.
    QTimer::singleShot(0, this, [this] {
        if (!active_) return;
        window_->resizeDocks({animation_}, {static_cast<int>(window_->width() * kAnimationShare)}, Qt::Horizontal);
    });
}

bool PresentationMode::eventFilter(QObject* watched, QEvent* event)
{
    // Another screen or projector size: the animation keeps its share.
    if (watched == window_ && event->type() == QEvent::Resize && active_) sizeAnimation();
    return QObject::eventFilter(watched, event);
}

}  // namespace hsmc::ui
