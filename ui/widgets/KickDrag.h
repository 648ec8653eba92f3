// SPDX-License-Identifier: MIT
#pragma once
// Ctrl+drag on a PlantView pushes the plant (a kick, core/sim/KickPulse.h), as MuJoCo's viewer
// lets one push a model by hand.
//
// What a drag means: the press picks the part of the drawing nearest to it — a link, whose
// proximal joint the kick turns (the Pendubot's link 2: joint 2), or the cart body, which it
// slides. The size is the drag's component along the way the pressed point moves when that
// coordinate increases, scaled so that a drag of a quarter of the plant's drawn reach is the
// joint's reference kick (referenceKick), up to four times it for a drag of the whole reach; the
// sign follows the drag. GUI thread only.
#include "model/Types.h"
#include "plants/Plant.h"

#include <QObject>
#include <QPointF>

#include <optional>

namespace hsmc::ui {

class PlantView;

/// A kick chosen by a drag: the coordinate (core::Event::joint) and the generalised force.
struct KickPick {
    int joint = 0;
    double size = 0.0;  ///< N·m on a joint, N on the cart
};

/// A kick of coordinate joint that visibly disturbs the plant at its paper case and from which
/// both of the lab's controllers recover (a 50 ms pulse): N·m on a joint, N on the cart.
[[nodiscard]] double referenceKick(const core::Plant& plant, int joint);

/// The kick a drag from press to release (world points, m) on the plant drawn at state x asks for;
/// nullopt when the drag is too short to mean anything (under 1 % of the reach along the motion).
[[nodiscard]] std::optional<KickPick> pickKick(const core::Plant& plant, const core::State& x, core::Point2 press,
                                               core::Point2 release);

/// An event filter that turns Ctrl+drag on a PlantView into kickDragged, drawing the drag as a
/// line while it lasts. Install one per view with watch().
class KickDrag : public QObject {
    Q_OBJECT
public:
    explicit KickDrag(QObject* parent = nullptr) : QObject(parent) {}
    void watch(PlantView* view);

signals:
    void kickDragged(int joint, double size);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    PlantView* dragging_ = nullptr;
    QPointF from_, to_;
};

/// World point (m) drawn at widget pixel p of view (the inverse of PlantView::toWidget).
[[nodiscard]] core::Point2 toWorld(const PlantView& view, QPointF p);

}  // namespace hsmc::ui
