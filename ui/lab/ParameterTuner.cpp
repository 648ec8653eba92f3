// SPDX-License-Identifier: MIT
#include "ParameterTuner.h"

#include "ParameterPanel.h"
#include "ParameterSlider.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSlider>
#include <QTimer>

namespace hsmc::ui {

namespace {
constexpr int kOverlayMs = 5000;  // how long the overlay stays after the last selection or edit

// The symbol the panel shows left of the control ("c₁", "η"): the label in the control's grid row.
QString symbolOf(const ParameterSlider* control)
{
    const auto* grid =
        control->parentWidget() ? qobject_cast<QGridLayout*>(control->parentWidget()->layout()) : nullptr;
    if (!grid) return control->name();
    int row = 0, col = 0, rs = 0, cs = 0;
    grid->getItemPosition(grid->indexOf(control), &row, &col, &rs, &cs);
    const QLayoutItem* item = grid->itemAtPosition(row, 0);
    const auto* label = item ? qobject_cast<QLabel*>(item->widget()) : nullptr;
    return label ? label->text() : control->name();
}
}  // namespace

ParameterTuner::ParameterTuner(ParameterPanel* panel, QWidget* overlayHost, QWidget* shortcutHost)
    : QObject(shortcutHost), panel_(panel), host_(overlayHost)
{
    overlay_ = new QLabel(host_);
    overlay_->setObjectName(QStringLiteral("tuningOverlay"));
    overlay_->setAttribute(Qt::WA_TransparentForMouseEvents);
    overlay_->setAlignment(Qt::AlignCenter);
    overlay_->setTextFormat(Qt::RichText);
    overlay_->setStyleSheet(
        QStringLiteral("QLabel#tuningOverlay { color: #3b1f66; background: rgba(255, 255, 255, 225);"
                       " border: 2px solid #6a3d9a; border-radius: 8px; padding: 6px 16px; }"));
    overlay_->hide();
    host_->installEventFilter(this);
    fade_ = new QTimer(this);
    fade_->setSingleShot(true);
    fade_->setInterval(kOverlayMs);
    connect(fade_, &QTimer::timeout, overlay_, &QWidget::hide);

    auto make = [this, shortcutHost](const QString& name, const QString& text, const QList<QKeySequence>& keys,
                                     auto&& slot) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WindowShortcut);
        a->setEnabled(false);
        a->setStatusTip(
            tr("Presentation mode, with the panels hidden: %1").arg(text.toLower().remove(QLatin1Char('&'))));
        connect(a, &QAction::triggered, this, slot);
        shortcutHost->addAction(a);
        actions_ << a;
    };
    make(QStringLiteral("actionNextParameter"), tr("Tune the &next parameter"), {QKeySequence(Qt::Key_Tab)},
         [this] { cycle(+1); });
    make(QStringLiteral("actionPreviousParameter"), tr("Tune the pre&vious parameter"),
         {QKeySequence(Qt::SHIFT | Qt::Key_Backtab), QKeySequence(Qt::Key_Backtab)}, [this] { cycle(-1); });
    make(QStringLiteral("actionParameterUp"), tr("&Increase it"), {QKeySequence(Qt::Key_Up)}, [this] { nudge(+1); });
    make(QStringLiteral("actionParameterDown"), tr("&Decrease it"), {QKeySequence(Qt::Key_Down)},
         [this] { nudge(-1); });
    make(QStringLiteral("actionParameterPageUp"), tr("Increase it by a &large step"), {QKeySequence(Qt::Key_PageUp)},
         [this] { nudge(+1, true); });
    make(QStringLiteral("actionParameterPageDown"), tr("Decrease it by a la&rge step"),
         {QKeySequence(Qt::Key_PageDown)}, [this] { nudge(-1, true); });

    // An edit from the panel itself (the docks shown again): the overlay follows it.
    connect(panel_, &ParameterPanel::parameterEdited, this, [this](Target, const QString& key, double) {
        if (!active_) return;
        selected_ = key;
        showOverlay();
    });
}

void ParameterTuner::setActive(bool on)
{
    active_ = on;
    for (QAction* a : actions_) a->setEnabled(on);
    if (!on) {
        fade_->stop();
        overlay_->hide();
        return;
    }
    if (!current()) {
        const QList<ParameterSlider*> all = controls();
        selected_ = all.isEmpty() ? QString() : all.front()->name();
    }
    showOverlay();
}

QList<ParameterSlider*> ParameterTuner::controls() const
{
    // In the panel's order (the order the controls were made): surfaces, law, fuzzy block, run.
    return panel_->findChildren<ParameterSlider*>();
}

ParameterSlider* ParameterTuner::current() const
{
    return selected_.isEmpty() ? nullptr : panel_->control(selected_);
}

bool ParameterTuner::select(const QString& key)
{
    if (!panel_->control(key)) return false;
    selected_ = key;
    showOverlay();
    return true;
}

void ParameterTuner::cycle(int direction)
{
    const QList<ParameterSlider*> all = controls();
    if (all.isEmpty()) return;
    const qsizetype n = all.size();
    qsizetype i = 0;
    for (qsizetype k = 0; k < n; ++k)
        if (all[k]->name() == selected_) i = (k + (direction >= 0 ? 1 : n - 1)) % n;
    selected_ = all[i]->name();
    showOverlay();
}

void ParameterTuner::nudge(int steps, bool page)
{
    // A plant switch rebuilds the controls: a key that is gone falls back to the first one.
    ParameterSlider* c = current();
    if (!c) {
        cycle(+1);
        c = current();
        if (!c) return;
    }
    // The control's own stepping, so the edit is the control's edit (edited(), then the panel).
    if (page)
        c->slider()->triggerAction(steps > 0 ? QAbstractSlider::SliderPageStepAdd : QAbstractSlider::SliderPageStepSub);
    else
        c->spinBox()->stepBy(steps);
    showOverlay();
}

void ParameterTuner::showOverlay()
{
    const ParameterSlider* c = current();
    if (!active_ || !c) {
        overlay_->hide();
        return;
    }
    QString where;
    if (const auto* box = qobject_cast<const QGroupBox*>(c->parentWidget())) where = box->title();
    if (const auto* target = panel_->findChild<QComboBox*>(QStringLiteral("targetBox"));
        target && c->name() != QStringLiteral("amplitude") && c->name() != QStringLiteral("ts"))
        where += QStringLiteral(" · ") + target->currentText();
    // The application's font (presentation mode enlarges it; a widget may not have caught up yet).
    QFont f = QApplication::font();
    const double pt = f.pointSizeF();
    overlay_->setFont(f);
    overlay_->setText(QStringLiteral("<div style='font-size:%1pt; font-weight:bold'>%2 = %3</div>"
                                     "<div style='font-size:%4pt'>%5</div>")
                          .arg(pt * 2.0, 0, 'f', 1)
                          .arg(symbolOf(c).toHtmlEscaped(), c->spinBox()->text().toHtmlEscaped())
                          .arg(pt, 0, 'f', 1)
                          .arg(where.toHtmlEscaped()));
    placeOverlay();
    overlay_->show();
    overlay_->raise();
    fade_->start();
}

void ParameterTuner::placeOverlay()
{
    overlay_->adjustSize();
    const QSize s = overlay_->size();
    // Centred, a little under the top: over the first row's plots, clear of the column titles.
    overlay_->move((host_->width() - s.width()) / 2, std::max(0, host_->height() / 8 - s.height() / 2));
}

bool ParameterTuner::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == host_ && event->type() == QEvent::Resize && overlay_->isVisible()) placeOverlay();
    return QObject::eventFilter(watched, event);
}

}  // namespace hsmc::ui
