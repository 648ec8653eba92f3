// SPDX-License-Identifier: MIT
#include "LabToolBar.h"

#include "LabActions.h"
#include "LabStatusBar.h"

#include <QAction>
#include <QActionGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>
#include <QWidgetAction>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace hsmc::ui {

namespace {
const double kRates[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 0.0};
const double kWindows[] = {2.0, 5.0, 10.0, 20.0, 60.0, 0.0};
}  // namespace

LabToolBar::LabToolBar(LabActions& actions, QAction* fuzzyEditor, QWidget* parent) : QToolBar(tr("Run"), parent)
{
    setObjectName(QStringLiteral("runToolBar"));
    setMovable(false);
    setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    addAction(actions.run);
    addAction(actions.step);
    addAction(actions.reset);
    addSeparator();

    demoHidden_ << addWidget(new QLabel(tr(" Plant "), this));
    plantBox_ = new QComboBox(this);
    plantBox_->setObjectName(QStringLiteral("plantBox"));
    plantBox_->setFocusPolicy(Qt::ClickFocus);
    for (QAction* a : actions.plants->actions()) plantBox_->addItem(a->text(), a->data());
    plantBox_->setToolTip(tr("Switch the plant (loads its paper case) — Ctrl+1 / Ctrl+2"));
    connect(plantBox_, &QComboBox::activated, this,
            [this](int i) { emit plantChosen(plantBox_->itemData(i).toString()); });
    addWidget(plantBox_);
    plantSeparator_ = addSeparator();

    demoHidden_ << addWidget(new QLabel(tr(" Rate "), this));
    rateBox_ = new QComboBox(this);
    rateBox_->setObjectName(QStringLiteral("rateBox"));
    rateBox_->setFocusPolicy(Qt::ClickFocus);
    for (double r : kRates) rateBox_->addItem(LabStatusBar::rateText(r), r);
    rateBox_->setCurrentIndex(3);
    rateBox_->setToolTip(
        tr("Simulated seconds per wall-clock second ([ slower, ] faster, Ctrl+F as fast as possible)"));
    connect(rateBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { emit rateChanged(rateBox_->itemData(i).toDouble()); });
    addWidget(rateBox_);
    connect(actions.faster, &QAction::triggered, this, [this] { stepRate(+1); });
    connect(actions.slower, &QAction::triggered, this, [this] { stepRate(-1); });
    connect(actions.fastest, &QAction::triggered, this,
            [this] { rateBox_->setCurrentIndex(static_cast<int>(std::size(kRates)) - 1); });

    auto* stopAt = new QCheckBox(tr("Stop at"), this);
    stopAt->setObjectName(QStringLiteral("durationCheck"));
    stopAt->setFocusPolicy(Qt::ClickFocus);
    stopAt->setToolTip(actions.duration->toolTip());
    connect(stopAt, &QCheckBox::toggled, actions.duration, &QAction::setChecked);
    connect(actions.duration, &QAction::toggled, stopAt, &QCheckBox::setChecked);
    durationBox_ = new QDoubleSpinBox(this);
    durationBox_->setObjectName(QStringLiteral("durationBox"));
    durationBox_->setRange(0.01, 36000.0);
    durationBox_->setDecimals(2);
    durationBox_->setSuffix(tr(" s"));
    durationBox_->setKeyboardTracking(false);
    durationBox_->setEnabled(false);
    connect(actions.duration, &QAction::toggled, durationBox_, &QWidget::setEnabled);
    connect(durationBox_, &QDoubleSpinBox::valueChanged, this, &LabToolBar::durationChanged);
    // What a demo does not need (setDemoOnly hides it): from here to the presentation toggle.
    const qsizetype demoEnd = QWidget::actions().size();
    addSeparator();
    addWidget(stopAt);
    addWidget(durationBox_);
    addSeparator();

    addWidget(new QLabel(tr(" Window "), this));
    windowBox_ = new QComboBox(this);
    windowBox_->setObjectName(QStringLiteral("windowBox"));
    windowBox_->setFocusPolicy(Qt::ClickFocus);
    for (double w : kWindows) windowBox_->addItem(w > 0 ? tr("last %1 s").arg(w) : tr("whole run"), w);
    windowBox_->setCurrentIndex(2);
    windowBox_->setToolTip(tr("Time axis: the last N seconds (scrolling) or the whole run (decimated)"));
    connect(windowBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { emit windowChanged(windowBox_->itemData(i).toDouble()); });
    addWidget(windowBox_);
    addSeparator();
    addAction(actions.overlay);
    if (fuzzyEditor) addAction(fuzzyEditor);
    addAction(actions.resetZoom);
    extras_ = QWidget::actions().mid(demoEnd);
    demoSeparator_ = addSeparator();
    addAction(actions.presentation);
    demoIconOnly_ = {actions.step, actions.reset};
}

void LabToolBar::addExtra(QWidget* widget)
{
    extras_ << insertWidget(demoSeparator_, widget);
}

void LabToolBar::setDemoOnly(bool on)
{
    // At 1.5 × the font the whole bar is ~1200 px: the demo keeps run with its word, step and
    // reset as icons (their tooltips say what), the choosers without their captions.
    for (QAction* a : demoIconOnly_)
        if (auto* b = qobject_cast<QToolButton*>(widgetForAction(a)))
            b->setToolButtonStyle(on ? Qt::ToolButtonIconOnly : toolButtonStyle());
    for (QAction* a : demoHidden_) a->setVisible(!on);
    for (QAction* a : extras_) {
        if (qobject_cast<QWidgetAction*>(a) || a->isSeparator()) {
            a->setVisible(!on);  // the toolbar's own choosers and separators
        } else if (on) {
            removeAction(a);  // shared with the menus, which keep it
        } else if (!actions().contains(a)) {
            insertAction(demoSeparator_, a);
        }
    }
}

void LabToolBar::addDemoAction(QAction* action)
{
    insertAction(plantSeparator_, action);
}

double LabToolBar::rate() const
{
    return rateBox_->currentData().toDouble();
}

void LabToolBar::setRate(double rate)
{
    for (int i = 0; i < rateBox_->count(); ++i)
        if (std::abs(rateBox_->itemData(i).toDouble() - rate) < 1e-9) rateBox_->setCurrentIndex(i);
}

void LabToolBar::stepRate(int direction)
{
    int i = rateBox_->currentIndex();
    const int last = static_cast<int>(std::size(kRates)) - 2;  // the last real-time rate
    i = i > last ? last : std::clamp(i + direction, 0, last);  // from "as fast as possible": 10×
    rateBox_->setCurrentIndex(i);
}

void LabToolBar::setPlant(const QString& plantId)
{
    const QSignalBlocker b(plantBox_);
    plantBox_->setCurrentIndex(std::max(0, plantBox_->findData(plantId)));
}

double LabToolBar::duration() const
{
    return durationBox_->value();
}

void LabToolBar::setDuration(double seconds)
{
    const QSignalBlocker b(durationBox_);
    durationBox_->setValue(seconds);
}

double LabToolBar::windowSeconds() const
{
    return windowBox_->currentData().toDouble();
}

bool LabToolBar::setWindowSeconds(double seconds)
{
    const int i = windowBox_->findData(seconds);
    if (i < 0) return false;
    windowBox_->setCurrentIndex(i);
    return true;
}

}  // namespace hsmc::ui
