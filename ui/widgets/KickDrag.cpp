// SPDX-License-Identifier: MIT
#include "KickDrag.h"

#include "PlantView.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hsmc::ui {

namespace {

constexpr double kEps = 1e-6;       // rad or m: the coordinate step that finds a point's motion
constexpr double kMaxFactor = 4.0;  // a drag of the whole reach: four reference kicks

core::Point2 lerp(const core::Point2& a, const core::Point2& b, double f)
{
    return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

double segmentAngle(const core::PlantPose& p, int s)
{
    return std::atan2(p.chain[s + 1].y - p.chain[s].y, p.chain[s + 1].x - p.chain[s].x);
}

core::State nudged(const core::State& x, int joint)
{
    core::State y = x;
    y[2 * joint] += kEps;
    return y;
}

// The coordinate whose joint sits at the start of link s: it turns link s but not link s − 1.
int proximalJoint(const core::Plant& plant, const core::State& x, const core::PlantPose& pose, int s)
{
    for (int j = 0; j < plant.subsystems(); ++j) {
        if (plant.stateUnit(2 * j) != "rad") continue;
        const core::PlantPose q = plant.pose(nudged(x, j));
        const bool turns =
            std::abs(std::remainder(segmentAngle(q, s) - segmentAngle(pose, s), 2 * std::numbers::pi)) > 0.5 * kEps;
        const bool turnsBefore = s > 0 && std::abs(std::remainder(segmentAngle(q, s - 1) - segmentAngle(pose, s - 1),
                                                                  2 * std::numbers::pi)) > 0.5 * kEps;
        if (turns && !turnsBefore) return j;
    }
    return -1;
}

int slider(const core::Plant& plant)
{
    for (int j = 0; j < plant.subsystems(); ++j)
        if (plant.stateUnit(2 * j) == "m") return j;
    return -1;
}

}  // namespace

double referenceKick(const core::Plant& plant, int joint)
{
    // What the plant declares (checked values for the paper's plants, a mass-matrix rule otherwise).
    return plant.referenceKick(joint);
}

std::optional<KickPick> pickKick(const core::Plant& plant, const core::State& x, core::Point2 press,
                                 core::Point2 release)
{
    const core::PlantPose pose = plant.pose(x);
    if (pose.chainSize < 2) return std::nullopt;
    // The nearest link, and where along it the press is.
    int link = 0;
    double along = 0.0, best = std::numeric_limits<double>::infinity();
    for (int s = 0; s + 1 < pose.chainSize; ++s) {
        const core::Point2 a = pose.chain[s], b = pose.chain[s + 1];
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        const double f = len2 > 0 ? std::clamp(((press.x - a.x) * dx + (press.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
        const core::Point2 q = lerp(a, b, f);
        const double d = std::hypot(press.x - q.x, press.y - q.y);
        if (d < best) best = d, link = s, along = f;
    }
    // On a cart, a press below the pivot (on the cart body or the track) slides the cart.
    int joint = -1;
    core::Point2 at = lerp(pose.chain[link], pose.chain[link + 1], along);
    if (pose.onCart && press.y < pose.chain[0].y + 0.02 * plant.reach()) {
        joint = slider(plant);
        at = pose.chain[0];
        link = -1;
    } else {
        joint = proximalJoint(plant, x, pose, link);
    }
    if (joint < 0) return std::nullopt;
    // How the pressed point moves as the coordinate grows: the drag along that way is the push.
    const core::PlantPose q = plant.pose(nudged(x, joint));
    const core::Point2 moved = link < 0 ? q.chain[0] : lerp(q.chain[link], q.chain[link + 1], along);
    const double vx = moved.x - at.x, vy = moved.y - at.y, v = std::hypot(vx, vy);
    if (!(v > 0.0)) return std::nullopt;
    const double drag = ((release.x - press.x) * vx + (release.y - press.y) * vy) / v;  // m
    const double reach = plant.reach();
    if (std::abs(drag) < 0.01 * reach) return std::nullopt;
    const double factor = std::clamp(drag / (0.25 * reach), -kMaxFactor, kMaxFactor);
    return KickPick{joint, factor * referenceKick(plant, joint)};
}

core::Point2 toWorld(const PlantView& view, QPointF p)
{
    const QPointF o = view.toWidget({0.0, 0.0});
    const double ppm = view.pixelsPerMetre();
    return {(p.x() - o.x()) / ppm, (o.y() - p.y()) / ppm};
}

void KickDrag::watch(PlantView* view)
{
    view->installEventFilter(this);
}

bool KickDrag::eventFilter(QObject* watched, QEvent* event)
{
    auto* view = qobject_cast<PlantView*>(watched);
    if (!view) return false;
    switch (event->type()) {
        case QEvent::MouseButtonPress: {
            auto* m = static_cast<QMouseEvent*>(event);
            if (m->button() != Qt::LeftButton || !(m->modifiers() & Qt::ControlModifier) || !view->plant())
                return false;
            dragging_ = view;
            from_ = to_ = m->position();
            return true;
        }
        case QEvent::MouseMove:
            if (dragging_ != view) return false;
            to_ = static_cast<QMouseEvent*>(event)->position();
            view->update();
            return true;
        case QEvent::MouseButtonRelease: {
            if (dragging_ != view || static_cast<QMouseEvent*>(event)->button() != Qt::LeftButton) return false;
            dragging_ = nullptr;
            to_ = static_cast<QMouseEvent*>(event)->position();
            view->update();
            if (const auto pick = pickKick(*view->plant(), view->state(), toWorld(*view, from_), toWorld(*view, to_)))
                emit kickDragged(pick->joint, pick->size);
            return true;
        }
        case QEvent::Paint: {
            if (dragging_ != view) return false;
            // The view paints itself first (QObject::event skips the filters), then the drag over it.
            static_cast<QObject*>(view)->event(event);
            QPainter p(view);
            p.setRenderHint(QPainter::Antialiasing);
            p.setPen(QPen(view->palette().color(QPalette::Highlight), 2.0, Qt::DashLine, Qt::RoundCap));
            p.drawLine(from_, to_);
            p.setBrush(view->palette().color(QPalette::Highlight));
            p.drawEllipse(to_, 4.0, 4.0);
            return true;
        }
        default:
            return false;
    }
}

}  // namespace hsmc::ui
