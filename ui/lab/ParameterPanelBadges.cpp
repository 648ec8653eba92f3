// SPDX-License-Identifier: MIT
// ParameterPanel's slope badges: c_i against its bound c_i0 beside (or under) each slope's
// slider, with the true plant's bound when it differs (apart from the controls, ParameterPanel.cpp).
#include "ParameterPanel.h"

#include "ParameterSlider.h"

#include "io/TextFormat.h"

#include <QGridLayout>
#include <QLabel>

#include <algorithm>

namespace hsmc::ui {

namespace {
QString sub(int i)
{
    return io::subscript(i);
}
}  // namespace

void ParameterPanel::addBadge(QWidget* surfaces, const QString& key)
{
    // The badge beside its slider, or under it when the dock is too narrow for the whole text
    // ("c₁ < c₁₀ = 66.97 ✓") in the same row (placeBadges): the row below is kept for it.
    auto* badge = new QLabel(surfaces);
    badge->setObjectName(QStringLiteral("badge_") + key);
    badge->setAlignment(Qt::AlignCenter);
    badge->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
    auto* grid = static_cast<QGridLayout*>(surfaces->layout());
    const int row = grid->rowCount() - 1;
    badgeRows_.insert(key, row);
    grid->addWidget(badge, row, 2);
    grid->addItem(new QSpacerItem(0, 0), row + 1, 0);  // keeps the row below free (empty: no height)
    badges_.insert(key, badge);
}

void ParameterPanel::placeBadges()
{
    if (!surfaces_ || badges_.isEmpty()) return;
    auto* grid = static_cast<QGridLayout*>(surfaces_->layout());
    // Beside the slider when label, slider, spin box and the badge's whole text fit the group.
    int need = 0;
    for (auto it = badges_.begin(); it != badges_.end(); ++it) {
        const int row = badgeRows_.value(it.key());
        const QLayoutItem* label = grid->itemAtPosition(row, 0);
        const ParameterSlider* control = controls_.value(it.key(), nullptr);
        if (!label || !control) continue;
        need = std::max(need, label->sizeHint().width() + control->minimumSizeHint().width() +
                                  it.value()->sizeHint().width() + 2 * grid->horizontalSpacing());
    }
    const QMargins m = grid->contentsMargins();
    const bool beside = surfaces_->contentsRect().width() - m.left() - m.right() >= need;
    if (beside == badgesBeside_) return;
    badgesBeside_ = beside;
    for (auto it = badges_.begin(); it != badges_.end(); ++it) {
        const int row = badgeRows_.value(it.key());
        grid->removeWidget(it.value());
        if (beside)
            grid->addWidget(it.value(), row, 2);
        else
            grid->addWidget(it.value(), row + 1, 1, 1, 2, Qt::AlignLeft | Qt::AlignTop);
    }
}

QString ParameterPanel::badgeText(int i, double c, double bound)
{
    // Built from parts: QString::arg would read "c%10" as placeholder 10. Two decimals, as the
    // bounds are quoted (66.97, 294.30); a symbol besides the colour, for colour-blind viewers.
    const QString ci = QStringLiteral("c") + io::subscript(i), ci0 = ci + io::subscript(0);
    if (!(c > 0.0)) return QStringLiteral("%1 ≤ 0 ✗").arg(ci);
    const bool ok = c < bound;
    return QStringLiteral("%1 %2 %3 = %4 %5")
        .arg(ci, ok ? QStringLiteral("<") : QStringLiteral("≥"), ci0, io::decimals(bound, 2),
             ok ? QStringLiteral("✓") : QStringLiteral("✗"));
}

void ParameterPanel::updateBadges()
{
    if (!plant_) return;
    const core::SubVec bounds = plant_->slopeBounds();
    for (auto it = badges_.begin(); it != badges_.end(); ++it) {
        const int i = it.key().mid(1).toInt() - 1;
        // What the slope's control shows: the user's value at once, the applied one after the report.
        const ParameterSlider* control = controls_.value(it.key(), nullptr);
        const double c = control ? control->value() : shown().c[i];
        const bool ok = c > 0.0 && c < bounds[i];
        const QString ci = QStringLiteral("c") + sub(i + 1);
        QLabel* b = it.value();
        const QString real = trueBounds_ ? tr(" · true %1").arg(io::decimals((*trueBounds_)[i], 2)) : QString();
        b->setText(badgeText(i + 1, c, bounds[i]) + real);
        b->setToolTip(tr("%1 = %2, bound %3 = %4 (the stability condition, Help ▸ The method): %5")
                          .arg(ci, QString::number(c, 'g', 4), ci + sub(0), io::decimals(bounds[i], 2),
                               ok ? tr("within the bound") : tr("outside the bound — stability is not guaranteed")) +
                      (trueBounds_ ? tr("\nThe true plant's bound, from its parameters: %1 (the controllers design "
                                        "against the model's).")
                                         .arg(io::decimals((*trueBounds_)[i], 2))
                                   : QString()));
        b->setProperty("within", ok);
        b->setStyleSheet(ok ? QStringLiteral("QLabel { color: #1b5e20; background: #e3f2e5; border-radius: 3px;"
                                             " padding: 1px 4px; }")
                            : QStringLiteral("QLabel { color: #b00020; background: #fde7ea; border-radius: 3px;"
                                             " padding: 1px 4px; font-weight: bold; }"));
    }
    placeBadges();  // a longer text may no longer fit beside its slider
}

}  // namespace hsmc::ui
