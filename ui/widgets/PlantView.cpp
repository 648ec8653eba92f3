// SPDX-License-Identifier: MIT
#include "PlantView.h"

#include "Palette.h"

#include <QFontInfo>
#include <QPainter>
#include <QPainterPath>
#include <QResizeEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hsmc::ui {

namespace {
// World windows, in units of the plant's reach R, that the layout fits into the widget.
// Pendubot: room for a full swing up and down. (The labels get their own band above the world
// window, so they never hide a link.) Sideways the window may be narrower than a full swing
// (1.8 R rather than 2.2 R): the lab's animation dock is tall and narrow, and near the upright
// — where the interesting motion is — a larger drawing matters more than a link laid flat.
constexpr double kPendubotXSpan = 1.8, kPendubotYMin = -1.12, kPendubotYMax = 1.12;
// Cart: rods above the cart, the track, its ticks and labels below; the width is whatever the
// widget's aspect gives (at least kCartMinXSpan), since the camera follows the cart anyway.
constexpr double kCartYMin = -0.66, kCartYMax = 1.12, kCartMinXSpan = 1.9;
// Cart body and wheels (R units): sized to look like a cart, not to any physical parameter.
constexpr double kCartW = 0.6, kCartH = 0.2, kWheelR = 0.065;
// A spatial plant (the rotary pendulum): the side view gets the Pendubot's heights and room for
// the arm and the pendulum laid along x; the top view a square with room for both laid flat.
constexpr double kSideXSpan = 2.1, kTopSpan = 2.15;

bool finite(const core::PlantPose& pose)
{
    for (int i = 0; i < pose.chainSize; ++i) {
        if (!std::isfinite(pose.chain[i].x) || !std::isfinite(pose.chain[i].y)) return false;
        if (pose.spatial &&
            !(std::isfinite(pose.chain3[i].x) && std::isfinite(pose.chain3[i].y) && std::isfinite(pose.chain3[i].z)))
            return false;
    }
    return pose.chainSize > 0;
}

double length(core::Point2 a, core::Point2 b)
{
    return std::hypot(b.x - a.x, b.y - a.y);
}

// A filled triangular head at `tip`, pointing along unit vector `dir` (screen coordinates).
void arrowHead(QPainter& p, QPointF tip, QPointF dir, double length, double halfWidth)
{
    const QPointF normal(-dir.y(), dir.x());
    const QPointF base = tip - dir * length;
    const QPointF pts[3] = {tip, base + normal * halfWidth, base - normal * halfWidth};
    p.drawPolygon(pts, 3);
}
}  // namespace

PlantView::PlantView(QWidget* parent) : QWidget(parent), accent_(palette::laneColour(core::controllerKinds().front()))
{
    // We paint every pixel ourselves; telling Qt saves it clearing the background each frame.
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    updateLayout();
}

void PlantView::setPlant(std::shared_ptr<const core::Plant> plant)
{
    plant_ = std::move(plant);
    x_ = core::State{};
    u_ = 0.0;
    t_ = 0.0;
    camX_ = 0.0;
    if (plant_) {
        reach_ = plant_->reach() > 0.0 ? plant_->reach() : 1.0;
        const core::PlantPose upright = plant_->pose(core::State{});
        onCart_ = upright.onCart;
        spatial_ = upright.spatial;
        // The upright reference rises from the first joint whose link points up at x = 0: the
        // pivot of the planar plants, the arm's end of the rotary pendulum (its arm lies flat).
        uprightFrom_ = 0;
        for (int i = 0; i + 1 < upright.chainSize; ++i) {
            const double dy = upright.chain[i + 1].y - upright.chain[i].y;
            if (dy > 0.5 * length(upright.chain[i], upright.chain[i + 1])) {
                uprightFrom_ = i;
                break;
            }
        }
        const double kick = plant_->referenceKick(plant_->drivenCoordinate());
        uRef_ = std::isfinite(kick) && kick > 0.0 ? kick : 1.0;
    }
    updateLayout();
    update();
}

void PlantView::setTitle(const QString& title)
{
    title_ = title;
    update();
}

void PlantView::setAccent(const QColor& colour)
{
    accent_ = colour;
    update();
}

void PlantView::setState(const core::State& x, double u, double t)
{
    x_ = x;
    u_ = u;
    t_ = t;
    followCart();
    update();  // coalesced by Qt: many calls before the next paint cost one repaint
}

void PlantView::setSamplePeriod(double ts)
{
    // As many decimals as the period has (1e-3 s: 3), so stepping shows every sample's time.
    const int d = std::isfinite(ts) && ts > 0.0 ? static_cast<int>(std::ceil(-std::log10(ts) - 1e-9)) : 3;
    timeDecimals_ = std::clamp(d, 0, 6);
    update();
}

QString PlantView::timeText() const
{
    return QStringLiteral("t = %1 s").arg(t_, 0, 'f', timeDecimals_);
}

void PlantView::setEffortScale(double uReference)
{
    if (std::isfinite(uReference) && uReference > 0.0) uRef_ = uReference;
    update();
}

QPointF PlantView::toWidget(const core::Point2& p) const
{
    return {originPx_.x() + (p.x - camX_) * ppm_, originPx_.y() - p.y * ppm_};
}

QPointF PlantView::toTopView(const core::Point2& p) const
{
    return {topOriginPx_.x() + p.x * ppm_, topOriginPx_.y() - p.y * ppm_};
}

double PlantView::tipRadius() const
{
    return linkWidth_ * 0.95;
}

void PlantView::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    updateLayout();
}

void PlantView::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::FontChange) {
        updateLayout();
        update();
    }
}

double PlantView::smallestTextPoints() const
{
    return std::min(
        {QFontInfo(titleFont_).pointSizeF(), QFontInfo(valueFont_).pointSizeF(), QFontInfo(tickFont_).pointSizeF()});
}

void PlantView::updateLayout()
{
    const double w = std::max(1, width()), h = std::max(1, height());
    const double base = std::min(w, h);
    // The text grows with the view, never below the widget's font (presentation mode enlarges it).
    const double fontPx = QFontInfo(font()).pixelSize();
    auto px = [fontPx](double size, double lo, double hi) { return int(std::max(std::clamp(size, lo, hi), fontPx)); };
    titleFont_ = font();
    titleFont_.setPixelSize(px(base * 0.085, 11.0, 40.0));
    titleFont_.setBold(true);
    valueFont_ = font();
    valueFont_.setPixelSize(px(base * 0.058, 9.0, 28.0));
    tickFont_ = font();
    tickFont_.setPixelSize(px(base * 0.042, 8.0, 20.0));

    // The label band (title, effort, time) sits above the world window, so a link never hides
    // behind a label; the world window gets the rest of the height.
    const double band = labelBandHeight();
    const double R = reach_;
    const double yMin = onCart_ ? kCartYMin : kPendubotYMin, yMax = onCart_ ? kCartYMax : kPendubotYMax;
    const double xSpan = onCart_ ? kCartMinXSpan : kPendubotXSpan;
    const double hWorld = std::max(1.0, h - band);
    if (spatial_) {
        // Two panes under the band, each with its caption line: beside each other when the
        // widget is wider than the panes' room is tall, else stacked (the lab's tall dock).
        const QFontMetricsF cfm(tickFont_);
        const double cap = cfm.ascent() + cfm.descent() + 4.0;
        if (w >= hWorld) {
            sidePane_ = QRectF(0, band, w / 2, hWorld);
            topPane_ = QRectF(w / 2, band, w / 2, hWorld);
        } else {
            sidePane_ = QRectF(0, band, w, hWorld / 2);
            topPane_ = QRectF(0, band + hWorld / 2, w, hWorld / 2);
        }
        auto fit = [&](const QRectF& pane, double xs, double ys) {
            return std::min(std::max(1.0, pane.height() - cap) / (ys * R), pane.width() / (xs * R));
        };
        ppm_ = std::min(fit(sidePane_, kSideXSpan, yMax - yMin), fit(topPane_, kTopSpan, kTopSpan));
        const double sideMid = sidePane_.top() + cap + 0.5 * (sidePane_.height() - cap);
        originPx_ = QPointF(sidePane_.center().x(), sideMid + 0.5 * (yMin + yMax) * R * ppm_);
        topOriginPx_ = QPointF(topPane_.center().x(), topPane_.top() + cap + 0.5 * (topPane_.height() - cap));
    } else {
        ppm_ = std::min(hWorld / ((yMax - yMin) * R), w / (xSpan * R));
        // Centre the world window in the space below the band; x = camX_ sits at the horizontal centre.
        originPx_ = QPointF(w / 2.0, band + hWorld / 2.0 + 0.5 * (yMin + yMax) * R * ppm_);
    }
    // Thick enough to read from the back of a lecture hall, thin enough for a small dock.
    // (The Pendubot's links are short against its swing room, so they get a larger share.)
    linkWidth_ = std::clamp((onCart_ ? 0.055 : 0.07) * R * ppm_, 3.0, 28.0);
    followCart();
}

bool PlantView::stackValues() const
{
    // The effort and the cart's position share a line when the widest of each fits beside the other.
    if (!onCart_) return false;
    const QFontMetricsF vfm(valueFont_);
    const double m = std::max(4.0, valueFont_.pixelSize() * 0.5);
    const double need = vfm.horizontalAdvance(QStringLiteral("F = \u2212999.99 N")) +
                        vfm.horizontalAdvance(QStringLiteral("x = \u22129.999 m")) + 2 * m + 12.0;
    return need > width();
}

double PlantView::labelBandHeight() const
{
    const QFontMetricsF tfm(titleFont_), vfm(valueFont_);
    const double m = std::max(4.0, valueFont_.pixelSize() * 0.5);
    const double line = vfm.ascent() + vfm.descent() + 4.0;
    return m + tfm.ascent() + tfm.descent() + line * (stackValues() ? 2.0 : 1.0);
}

void PlantView::followCart()
{
    if (!plant_ || !onCart_) {
        camX_ = 0.0;
        return;
    }
    const double xc = plant_->pose(x_).chain[0].x;  // the cart, where the pose puts it
    if (!std::isfinite(xc)) return;
    // Dead zone: the camera stays put while the cart (and a swing of its rods) is in view,
    // so small motions are seen against a still track; near an edge the track scrolls.
    const double halfW = 0.5 * width() / ppm_;
    const double room = std::max(0.0, halfW - (0.5 * kCartW + 0.45) * reach_);
    if (xc - camX_ > room) camX_ = xc - room;
    if (xc - camX_ < -room) camX_ = xc + room;
}

void PlantView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette::ground());
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);

    if (!plant_) {
        p.setPen(palette::mutedInk());
        p.setFont(valueFont_);
        p.drawText(rect(), Qt::AlignCenter, tr("No plant loaded"));
        return;
    }
    const core::PlantPose pose = plant_->pose(x_);
    const bool ok = finite(pose);

    if (onCart_)
        drawTrack(p);
    else
        drawBase(p);

    if (ok) {
        // Dashed upright reference through the pivot: where the controller wants every link.
        const int from = std::min(uprightFrom_, pose.chainSize - 1);
        double below = 0.0;  // the chain's length before the reference (the rotary pendulum's arm)
        for (int i = 0; i < from; ++i) {
            const core::Point3 a = pose.chain3[i], b = pose.chain3[i + 1];
            below +=
                pose.spatial ? std::hypot(b.x - a.x, b.y - a.y, b.z - a.z) : length(pose.chain[i], pose.chain[i + 1]);
        }
        const core::Point2 pivot = pose.chain[from];
        QPen ref(palette::reference(), std::max(1.5, linkWidth_ * 0.22), Qt::DashLine, Qt::FlatCap);
        p.setPen(ref);
        p.drawLine(toWidget(pivot), toWidget({pivot.x, pivot.y + 1.15 * std::max(0.2 * reach_, reach_ - below)}));

        if (onCart_) drawCart(p, pose);
        // The torque arc lies under the links (it is about joint 1, which they hide anyway);
        // the force arrow beside the cart never meets them. A spatial plant's torque turns it
        // about the vertical: its arc is in the top view.
        if (!onCart_ && !spatial_) drawTorqueArc(p);
        drawLinks(p, pose);
        if (onCart_) drawForceArrow(p, pose);
        if (spatial_) drawTopView(p, pose);
    }
    drawLabels(p, pose);
    if (!ok) {
        p.setPen(palette::warning());
        p.setFont(titleFont_);
        p.drawText(rect(), Qt::AlignCenter, tr("State not finite"));
    }
}

void PlantView::drawBase(QPainter& p) const
{
    // The Pendubot's motor housing and column: the links swing in front of it.
    const double R = reach_;
    const QPointF c = toWidget({0.0, 0.0});
    const double floorY = toWidget({0.0, -1.06 * R}).y();
    const double colW = 0.13 * R * ppm_;
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0xe3, 0xe6, 0xe9));
    p.drawRect(QRectF(c.x() - colW / 2, c.y(), colW, floorY - c.y()));
    const double hs = 0.13 * R * ppm_;
    p.setBrush(QColor(0xce, 0xd4, 0xda));
    p.drawRoundedRect(QRectF(c.x() - hs, c.y() - hs, 2 * hs, 2 * hs), hs * 0.25, hs * 0.25);
    p.setPen(QPen(palette::track(), std::max(2.0, linkWidth_ * 0.3), Qt::SolidLine, Qt::FlatCap));
    p.drawLine(QPointF(c.x() - 0.45 * R * ppm_, floorY), QPointF(c.x() + 0.45 * R * ppm_, floorY));
}

void PlantView::drawTrack(QPainter& p) const
{
    const double R = reach_;
    const double trackY = toWidget({0.0, -(kCartH + 2 * kWheelR) * R}).y();
    const double w = width();
    p.setPen(QPen(palette::track(), std::max(2.0, linkWidth_ * 0.35), Qt::SolidLine, Qt::FlatCap));
    p.drawLine(QPointF(0, trackY), QPointF(w, trackY));

    // Tick spacing: the finest "nice" step whose labels do not collide at this scale.
    const QFontMetricsF fm(tickFont_);
    const double minPx = fm.horizontalAdvance(QStringLiteral("−0.00 m")) * 1.3;
    static constexpr double steps[] = {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
    double step = 10.0;
    for (double s : steps)
        if (s * ppm_ >= minPx) {
            step = s;
            break;
        }
    const int decimals = step < 0.1 ? 2 : (step < 1.0 ? 1 : 0);
    const double halfW = 0.5 * w / ppm_;
    const double first = std::floor((camX_ - halfW) / step) * step;
    const double majorLen = std::max(5.0, 0.07 * R * ppm_), minorLen = majorLen * 0.55;
    p.setFont(tickFont_);
    for (double xm = first; xm <= camX_ + halfW + step; xm += step) {
        const double snapped = std::round(xm / step) * step;  // no drift from repeated adds
        for (int half = 0; half < 2; ++half) {
            const double tx = snapped + half * step / 2;
            const double px = toWidget({tx, 0.0}).x();
            p.setPen(QPen(palette::track(), half ? 1.2 : 1.8));
            p.drawLine(QPointF(px, trackY), QPointF(px, trackY + (half ? minorLen : majorLen)));
        }
        const double px = toWidget({snapped, 0.0}).x();
        const bool zero = std::abs(snapped) < step * 1e-6;
        QString label = zero ? QStringLiteral("0 m") : QString::number(snapped, 'f', decimals);
        label.replace(QLatin1Char('-'), QChar(0x2212));  // a real minus sign reads better
        p.setPen(zero ? palette::ink() : palette::mutedInk());
        const double tw = fm.horizontalAdvance(label);
        if (px - tw / 2 < 1.0 || px + tw / 2 > w - 1.0) continue;  // a clipped label misleads
        p.drawText(QPointF(px - tw / 2, trackY + majorLen + fm.ascent() + 2), label);
    }
}

void PlantView::drawCart(QPainter& p, const core::PlantPose& pose) const
{
    const double R = reach_;
    const double xc = pose.chain[0].x;
    const QPointF tl = toWidget({xc - 0.5 * kCartW * R, 0.04 * R});
    const QPointF br = toWidget({xc + 0.5 * kCartW * R, -kCartH * R});
    const QRectF body(tl, br);
    const double wheelPx = kWheelR * R * ppm_;
    p.setPen(QPen(palette::ink(), std::max(1.5, linkWidth_ * 0.2)));
    p.setBrush(QColor(0x5f, 0x6b, 0x76));
    for (double fx : {-0.3, 0.3}) {
        const QPointF c = toWidget({xc + fx * kCartW * R, -kCartH * R});
        p.drawEllipse(c, wheelPx, wheelPx);
    }
    p.setBrush(QColor(0xd9, 0xde, 0xe3));
    p.drawRoundedRect(body, body.height() * 0.18, body.height() * 0.18);
}

void PlantView::drawLinks(QPainter& p, const core::PlantPose& pose) const
{
    // Outline under each link keeps it legible over the track, the column and the other view.
    // Alternating shades tell the links apart where they fold over each other.
    const QColor colours[2] = {accent_.darker(135), accent_};
    for (int i = 0; i + 1 < pose.chainSize; ++i) {
        const QPointF a = toWidget(pose.chain[i]), b = toWidget(pose.chain[i + 1]);
        p.setPen(QPen(palette::ink(), linkWidth_ + 3.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a, b);
        p.setPen(QPen(colours[i % 2], linkWidth_, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a, b);
    }
    // Joints: white with an ink ring (the pivot and the elbows), the tip a solid accent disc.
    const double jr = linkWidth_ * 0.62;
    p.setPen(QPen(palette::ink(), std::max(1.5, linkWidth_ * 0.22)));
    p.setBrush(Qt::white);
    for (int i = 0; i + 1 < pose.chainSize; ++i) p.drawEllipse(toWidget(pose.chain[i]), jr, jr);
    p.setBrush(accent_);
    p.drawEllipse(toWidget(pose.chain[pose.chainSize - 1]), tipRadius(), tipRadius());
}

void PlantView::drawTopView(QPainter& p, const core::PlantPose& pose) const
{
    // The pane's divider, then the same drawing (links, joints, torque arc) moved to the top
    // view: toWidget is a translation of toTopView, so the painter's translation does it.
    p.setPen(QPen(palette::track(), 1.0));
    if (topPane_.top() > sidePane_.top())
        p.drawLine(QPointF(topPane_.left() + 6, topPane_.top()), QPointF(topPane_.right() - 6, topPane_.top()));
    else
        p.drawLine(QPointF(topPane_.left(), topPane_.top() + 6), QPointF(topPane_.left(), topPane_.bottom() - 6));
    core::PlantPose top = pose;
    top.onCart = false;
    for (int i = 0; i < pose.chainSize; ++i) top.chain[i] = {pose.chain3[i].x, pose.chain3[i].y};
    p.save();
    p.translate(topOriginPx_ - originPx_);  // off a cart camX_ is 0
    // The first link's circle (the arm's path about the vertical axis), dashed like the upright.
    if (pose.chainSize >= 2) {
        const double r = length(top.chain[0], top.chain[1]) * ppm_;
        p.setPen(QPen(palette::reference(), std::max(1.5, linkWidth_ * 0.22), Qt::DashLine, Qt::FlatCap));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(toWidget(top.chain[0]), r, r);
    }
    // The motor seen from above, under the links.
    const double hs = 0.13 * reach_ * ppm_;
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0xce, 0xd4, 0xda));
    p.drawEllipse(toWidget(top.chain[0]), hs, hs);
    drawTorqueArc(p);
    drawLinks(p, top);
    p.restore();
}

void PlantView::drawForceArrow(QPainter& p, const core::PlantPose& pose) const
{
    if (!std::isfinite(u_) || std::abs(u_) < 1e-9) return;
    const double R = reach_;
    const double dir = u_ > 0 ? 1.0 : -1.0;
    // tanh: small forces stay visible, the large initial kick stays on screen.
    const double len = 1.1 * R * ppm_ * std::tanh(std::abs(u_) / uRef_);
    const QPointF start = toWidget({pose.chain[0].x + dir * (0.5 * kCartW + 0.04) * R, -0.5 * kCartH * R});
    const double head = std::min(len, std::max(8.0, linkWidth_ * 1.8));
    const QPointF tip = start + QPointF(dir * len, 0.0);
    p.setPen(QPen(palette::effort(), std::max(2.5, linkWidth_ * 0.5), Qt::SolidLine, Qt::FlatCap));
    p.drawLine(start, tip - QPointF(dir * head * 0.8, 0.0));
    p.setPen(Qt::NoPen);
    p.setBrush(palette::effort());
    arrowHead(p, tip, QPointF(dir, 0.0), head, head * 0.55);
}

void PlantView::drawTorqueArc(QPainter& p) const
{
    if (!std::isfinite(u_) || std::abs(u_) < 1e-9) return;
    // The arc starts at the upright (the dashed line) and sweeps in the torque's sense:
    // counter-clockwise for u > 0, which is the sense of increasing q1.
    const double r = 0.3 * reach_ * ppm_;
    const double sweepDeg = 300.0 * std::tanh(std::abs(u_) / uRef_);
    const double dir = u_ > 0 ? 1.0 : -1.0;
    const QPointF c = toWidget({0.0, 0.0});
    const QRectF box(c.x() - r, c.y() - r, 2 * r, 2 * r);
    const double head = std::max(8.0, linkWidth_ * 1.8);
    // Stop the stroke under the head so the round end of the pen does not poke through it.
    const double headDeg = std::min(sweepDeg, head / r * 180.0 / std::numbers::pi * 0.7);
    QPen pen(palette::effort(), std::max(2.5, linkWidth_ * 0.5), Qt::SolidLine, Qt::FlatCap);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawArc(box, 90 * 16, int(dir * (sweepDeg - headDeg) * 16));
    const double endRad = (90.0 + dir * sweepDeg) * std::numbers::pi / 180.0;
    // Screen y points down, so the world tangent (−sin, cos) becomes (−sin, −cos).
    const QPointF tip(c.x() + r * std::cos(endRad), c.y() - r * std::sin(endRad));
    const QPointF tangent(-std::sin(endRad) * dir, -std::cos(endRad) * dir);
    p.setPen(Qt::NoPen);
    p.setBrush(palette::effort());
    arrowHead(p, tip, tangent, head, head * 0.55);
}

}  // namespace hsmc::ui
