// SPDX-License-Identifier: MIT
#pragma once
// PlantView: the live drawing of one plant — links, joints, the cart on its track, the control
// effort (a force arrow on the cart, a torque arc at a driven joint) with its value, the
// controller's name in its accent colour and the simulation time. Any chain the plant's pose
// gives is drawn (a cart and up to four points); a plant that moves in 3-D (PlantPose::spatial,
// the rotary pendulum) is drawn twice in the same widget, a side view and a top view, labelled,
// side by side in a wide widget and one above the other in a tall one.
//
// The scale is fixed per plant (set in setPlant from Plant::reach() and the widget size), so a
// swing looks as large as it is and two views side by side are comparable. The cart view
// follows the cart with a dead zone: the track scrolls under it only when it nears an edge.
// setState() stores the values and schedules one repaint; painting is a handful of primitives.
#include "model/Types.h"
#include "plants/Plant.h"

#include <QColor>
#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

namespace hsmc::ui {

class PlantView : public QWidget {
    Q_OBJECT
public:
    explicit PlantView(QWidget* parent = nullptr);

    /// Geometry and scale; resets the view (camera back to the origin, effort scale to the
    /// plant's default). nullptr shows a placeholder.
    void setPlant(std::shared_ptr<const core::Plant> plant);
    /// The controller's name, drawn top-left in the accent colour, e.g. "HRSMC".
    void setTitle(const QString& title);
    /// The controller's colour in the plots; the links and title use it.
    void setAccent(const QColor& colour);
    /// State x (controller coordinates), effort u (N·m or N) and sim time t (s); schedules a
    /// repaint. Call at most once per frame.
    void setState(const core::State& x, double u, double t);
    /// The sample period (s): the time is drawn to its last digit (1 ms: "t = 1.234 s").
    void setSamplePeriod(double ts);
    [[nodiscard]] QString timeText() const;
    /// The plant drawn (nullptr: none); the state and time drawn now (the last setState()).
    [[nodiscard]] const std::shared_ptr<const core::Plant>& plant() const { return plant_; }
    [[nodiscard]] const core::State& state() const { return x_; }
    [[nodiscard]] double time() const { return t_; }

    /// |u| that draws at tanh(1) ≈ 76 % of the longest arrow / arc (N or N·m). Default: the
    /// plant's reference kick at its driven coordinate. Use the same value in views you compare.
    void setEffortScale(double uReference);
    [[nodiscard]] double effortScale() const { return uRef_; }

    /// Where world point p (m) is drawn, in widget pixels (for tests and overlays); a spatial
    /// plant: p in its side view (x, z).
    [[nodiscard]] QPointF toWidget(const core::Point2& p) const;
    /// A spatial plant: where point p (m; x right, y away) of its top view is drawn.
    [[nodiscard]] QPointF toTopView(const core::Point2& p) const;
    /// Whether the plant is drawn as a side view and a top view (PlantPose::spatial).
    [[nodiscard]] bool spatial() const { return spatial_; }
    /// A spatial plant: the two panes (side view, top view) in widget pixels; empty otherwise.
    [[nodiscard]] QRectF sidePane() const { return spatial_ ? sidePane_ : QRectF(); }
    [[nodiscard]] QRectF topPane() const { return spatial_ ? topPane_ : QRectF(); }
    /// The fixed drawing scale, px per metre.
    [[nodiscard]] double pixelsPerMetre() const { return ppm_; }
    /// Drawn radius of the tip marker, px.
    [[nodiscard]] double tipRadius() const;
    /// The boxes of the texts drawn over the plant (title, effort, time, the cart's position), in
    /// widget pixels: for the tests (none overlaps another, each inside the widget).
    [[nodiscard]] std::vector<QRectF> labelRects() const;
    /// The smallest text drawn (title, values, ticks), in points: never below the widget's font.
    [[nodiscard]] double smallestTextPoints() const;

    [[nodiscard]] QSize sizeHint() const override { return {420, 340}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {160, 120}; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void updateLayout();                           // scale, origin and fonts from the widget size
    [[nodiscard]] double labelBandHeight() const;  // px above the drawing for the labels
    [[nodiscard]] bool stackValues() const;        // the cart's position under the effort (narrow view)
    [[nodiscard]] int effortDecimals() const;      // of the effort's value, from the effort scale
    void followCart();                             // moves the camera so the cart stays in view
    void drawTrack(QPainter& p) const;
    void drawCart(QPainter& p, const core::PlantPose& pose) const;
    void drawBase(QPainter& p) const;
    void drawLinks(QPainter& p, const core::PlantPose& pose) const;
    void drawTopView(QPainter& p, const core::PlantPose& pose) const;
    void drawForceArrow(QPainter& p, const core::PlantPose& pose) const;
    void drawTorqueArc(QPainter& p) const;
    void drawLabels(QPainter& p, const core::PlantPose& pose) const;
    struct Label {
        QString text;
        QPointF baseline;
        QRectF box;  // what haloText fills
        QFont font;
        QColor colour;
    };
    [[nodiscard]] std::vector<Label> labels(const core::PlantPose& pose) const;

    std::shared_ptr<const core::Plant> plant_;
    QString title_;
    QColor accent_;
    core::State x_{};
    double u_ = 0.0;
    double t_ = 0.0;
    int timeDecimals_ = 3;
    double uRef_ = 1.0;

    // World window (m) the layout fits into the widget, and the resulting mapping.
    double reach_ = 1.0;
    bool onCart_ = false;
    bool spatial_ = false;
    int uprightFrom_ = 0;  // the chain point the upright reference rises from (the first link up at x = 0)
    QRectF sidePane_, topPane_;
    QPointF topOriginPx_;     // where the top view's (0, 0) is drawn
    double ppm_ = 100.0;      // px per metre
    QPointF originPx_;        // where world (camX_, 0) is drawn
    double camX_ = 0.0;       // world x at the horizontal centre (cart view only)
    double linkWidth_ = 8.0;  // px
    QFont titleFont_, valueFont_, tickFont_;
};

}  // namespace hsmc::ui
