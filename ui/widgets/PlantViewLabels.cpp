// SPDX-License-Identifier: MIT
// PlantView's texts: the title, the effort, the time, the cart's position and, for a spatial
// plant, the captions of its two views (apart from the drawing, which is PlantView.cpp).
#include "PlantView.h"

#include "Palette.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
// Text over a translucent patch of the ground colour, so a link or the reference line passing
// behind a label does not make it unreadable.
void haloText(QPainter& p, QPointF baseline, const QString& text, const QColor& colour)
{
    const QFontMetricsF fm(p.font());
    const QRectF box(baseline.x() - 3, baseline.y() - fm.ascent() - 1, fm.horizontalAdvance(text) + 6,
                     fm.ascent() + fm.descent() + 2);
    QColor g = palette::ground();
    g.setAlpha(215);
    p.fillRect(box, g);
    p.setPen(colour);
    p.drawText(baseline, text);
}
}  // namespace

int PlantView::effortDecimals() const
{
    // Three significant digits of the plant's usual effort (2 for the Pendubot's 2 N·m and the
    // carts' newtons, 4 for a small rotary pendulum's hundredths of a newton-metre).
    const int d = 2 - static_cast<int>(std::floor(std::log10(uRef_)));
    return std::clamp(d, 2, 5);
}

std::vector<PlantView::Label> PlantView::labels(const core::PlantPose& pose) const
{
    const QFontMetricsF tfm(titleFont_), vfm(valueFont_);
    const double m = std::max(4.0, valueFont_.pixelSize() * 0.5);
    std::vector<Label> out;
    auto add = [&](const QString& text, QPointF baseline, const QFont& font, const QColor& colour) {
        const QFontMetricsF fm(font);
        const QRectF box(baseline.x() - 3, baseline.y() - fm.ascent() - 1, fm.horizontalAdvance(text) + 6,
                         fm.ascent() + fm.descent() + 2);
        out.push_back({text, baseline, box, font, colour});
    };
    double y = m + tfm.ascent();
    if (!title_.isEmpty()) {
        add(title_, QPointF(m, y), titleFont_, accent_);
        y += tfm.descent();
    }
    const QString unit =
        plant_ ? QString::fromUtf8(plant_->inputUnit().data(), qsizetype(plant_->inputUnit().size())) : QString();
    const QString sym = plant_ && plant_->inputUnit() == "N" ? QStringLiteral("F") : QStringLiteral("τ");
    QString effort = QStringLiteral("%1 = %2 %3")
                         .arg(sym,
                              QString::number(std::abs(u_) < 0.5 * std::pow(10.0, -effortDecimals()) ? 0.0 : u_, 'f',
                                              effortDecimals()),
                              unit);
    if (!effort.contains(QLatin1Char('-'))) effort.insert(effort.indexOf(QLatin1Char('=')) + 2, QLatin1Char('+'));
    effort.replace(QLatin1Char('-'), QChar(0x2212));
    add(effort, QPointF(m, y + vfm.ascent() + 2), valueFont_, palette::effort());

    const QString time = timeText();
    add(time, QPointF(width() - m - vfm.horizontalAdvance(time), m + tfm.ascent()), valueFont_, palette::ink());
    if (onCart_ && pose.chainSize > 0) {
        QString pos = QStringLiteral("x = %1 m")
                          .arg(QString::asprintf("%+.3f", std::abs(pose.chain[0].x) < 0.0005 ? 0.0 : pose.chain[0].x));
        pos.replace(QLatin1Char('-'), QChar(0x2212));
        // Right-aligned beside the effort, or under it where the view is too narrow for both.
        const bool stacked = stackValues();
        const double baseline = y + vfm.ascent() + 2 + (stacked ? vfm.ascent() + vfm.descent() + 4.0 : 0.0);
        const double x = stacked ? m : width() - m - vfm.horizontalAdvance(pos);
        add(pos, QPointF(x, baseline), valueFont_, palette::mutedInk());
    }
    if (spatial_) {
        // Each pane's caption on its own line at the pane's top, under the band.
        const QFontMetricsF cfm(tickFont_);
        add(tr("side view"), QPointF(sidePane_.left() + m, sidePane_.top() + 2 + cfm.ascent()), tickFont_,
            palette::mutedInk());
        add(tr("top view"), QPointF(topPane_.left() + m, topPane_.top() + 2 + cfm.ascent()), tickFont_,
            palette::mutedInk());
    }
    return out;
}

std::vector<QRectF> PlantView::labelRects() const
{
    std::vector<QRectF> out;
    for (const Label& l : labels(plant_ ? plant_->pose(x_) : core::PlantPose{})) out.push_back(l.box);
    return out;
}

void PlantView::drawLabels(QPainter& p, const core::PlantPose& pose) const
{
    for (const Label& l : labels(pose)) {
        p.setFont(l.font);
        haloText(p, l.baseline, l.text, l.colour);
    }
}

}  // namespace hsmc::ui
