// SPDX-License-Identifier: MIT
#pragma once
// FuzzyEditor: HRFSMC's fuzzy block (help: method.md, section 6) as something a student can grab.
//  - Left, top: the seven input memberships A..G over z = S_n / S_scale. Each peak has a
//    diamond handle; drag it sideways. A peak stops just short of its neighbours (its handle
//    turns red and the hint says why) — the order of the sets is never changed behind the
//    user's back, so paramsEdited always carries valid, strictly increasing peaks.
//  - Left, bottom: the seven output centres y_j as spin boxes, coloured like their sets.
//  - Right: what the controller really applies, eta(S_n)·sgn(S_n) over S_n, computed with
//    core::FuzzyGain::eta (k1 included), the default k1·sat(S_n/S_scale) dashed for comparison,
//    and a marker at the running controller's S_n.
//  - Below the centres: Export… / Import… of the gain as a .fis or .fll file (FuzzyFileActions).
// Every change redraws the curve at once; paramsEdited is emitted for user edits only.
#include "control/ControllerParams.h"

#include <QLabel>
#include <QPoint>
#include <QPointF>
#include <QPolygonF>
#include <QWidget>

#include <array>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;
class QDoubleSpinBox;

namespace hsmc::ui {

class FuzzyFileActions;

class FuzzyEditor : public QWidget {
    Q_OBJECT
public:
    explicit FuzzyEditor(QWidget* parent = nullptr);

    /// Shows `fuzzy` and the input scale S_scale (> 0); emits nothing.
    void setParams(const core::FuzzyParams& fuzzy, double sScale);
    [[nodiscard]] core::FuzzyParams params() const { return f_; }
    [[nodiscard]] double sScale() const { return sScale_; }
    /// Marker at the running HRFSMC's S_n (same units as S_n; clamped to the plot's range).
    void setLiveSurface(double Sn);
    [[nodiscard]] double liveSurface() const { return liveSn_; }
    /// Loads a gain read from a file as a user edit: paramsEdited (as after a drag), then
    /// scaleEdited if S_scale changed. With nobody connected to scaleEdited a new S_scale is not
    /// taken (the simulation would not run with it): returns false and keeps sScale().
    bool importParams(const core::FuzzyParams& fuzzy, double sScale);

    /// Smallest gap a dragged peak keeps to its neighbour, in z.
    static constexpr double kMinPeakGap = 0.02;

    // For tests and for embedding: the parts, and where things are drawn.
    [[nodiscard]] QwtPlot* membershipPlot() const { return memberPlot_; }
    [[nodiscard]] QwtPlot* switchingPlot() const { return switchPlot_; }
    [[nodiscard]] QDoubleSpinBox* centreSpinBox(int j) const { return centreBoxes_.at(j); }
    [[nodiscard]] FuzzyFileActions* fileActions() const { return files_; }
    /// The switching curve's samples (S_n, eta(S_n)·sgn(S_n)) as drawn.
    [[nodiscard]] QPolygonF switchingSamples() const;
    /// Centre of peak j's handle in membership-plot canvas pixels.
    [[nodiscard]] QPointF peakHandlePosition(int j) const;
    /// True while the user drags a peak (a caller showing new parameters should wait for the release).
    [[nodiscard]] bool isDragging() const { return dragIndex_ >= 0; }
    /// True while a drag is held against a neighbour (the handle is drawn red).
    [[nodiscard]] bool isPeakBlocked() const { return blocked_; }
    [[nodiscard]] QString hintText() const { return hint_->text(); }

signals:
    void paramsEdited(const hsmc::core::FuzzyParams& fuzzy);  ///< a user edit; peaks always ordered
    /// A drag of a peak ended (its last position was the last paramsEdited).
    void dragFinished();
    void scaleEdited(double sScale);  ///< an imported S_scale (> 0)

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void buildMembershipPlot();
    void buildSwitchingPlot();
    void refreshMemberships();
    void refreshSwitching();
    void refreshLiveMarker();
    void scheduleLiveReplot();
    void refreshHandles();
    void syncCentreBoxes();
    [[nodiscard]] int handleAt(QPointF canvasPos) const;
    void dragTo(double canvasX);
    void setBlocked(bool blocked, int neighbour);
    [[nodiscard]] double zMin() const { return zLo_; }
    [[nodiscard]] double zMax() const { return zHi_; }

    core::FuzzyParams f_{};
    double sScale_ = 1.0;
    double liveSn_ = 0.0;
    // The z range shown (and the limit of a drag): ±1.3, widened by setParams for peaks
    // beyond it. Fixed during a drag, so pushing a shoulder outwards cannot grow it forever.
    double zLo_ = -1.3, zHi_ = 1.3;
    bool updating_ = false;  // true while setParams writes the spin boxes: no signal
    int dragIndex_ = -1;
    bool blocked_ = false;
    bool replotPending_ = false;  // a deferred live-marker replot is queued
    bool liveDirty_ = false;      // S_n changed while hidden
    QPoint lastLivePx_{-1, -1};   // where the live marker was last drawn (canvas px)

    QwtPlot* memberPlot_ = nullptr;
    QwtPlot* switchPlot_ = nullptr;
    std::array<QwtPlotCurve*, core::kFuzzySets> setCurves_{};
    std::array<QwtPlotMarker*, core::kFuzzySets> handles_{};
    QwtPlotMarker* liveZ_ = nullptr;
    QwtPlotCurve* switchCurve_ = nullptr;
    QwtPlotCurve* satCurve_ = nullptr;
    QwtPlotMarker* liveLine_ = nullptr;
    QwtPlotMarker* livePoint_ = nullptr;
    std::array<QDoubleSpinBox*, core::kFuzzySets> centreBoxes_{};
    QLabel* hint_ = nullptr;
    FuzzyFileActions* files_ = nullptr;
};

}  // namespace hsmc::ui
