// SPDX-License-Identifier: MIT
#pragma once
// PlotPanel: the grid of live Qwt plots. Each row shows a list of the plant's signals (PlotRow,
// PlotRows.h; by default the positions x1, x3 and, for the cart double pendulum, x5, the control
// effort u and the sliding surfaces s_i and S_n); columns are the two lanes (HRSMC | HRFSMC by
// default), or one column with both overlaid.
//
// GUI thread only. The panel owns one TraceBuffer per lane, holding every signal of the plant's
// catalogue; the lab window appends the samples it drains from the bridge and calls refresh()
// once per frame, which sets the shared time window, gives both columns of a row the same
// y-range and replots each plot once. No signal is emitted per sample.
//
// Mouse: drag a rectangle to zoom (right click: back), middle-drag to pan, wheel to magnify. A
// zoom or pan in one plot moves the time axis of every plot and the y-axis of its row partner
// (ZoomLink); resetZoom() returns to following the run.
//
// A reference run (keepReference(), PlotPanelReference.cpp) is drawn under the live curves of
// every plot, in a pale wide pen (referencePen): a decimated copy of both lanes' buffers
// (ReferenceTrace), kept through replots, zooms, row changes and clear(), dropped by
// clearReference(). Which signals each row shows can be chosen (chooseRows(), by catalogue id).
#include "EditMarks.h"
#include "PlotExport.h"
#include "PlotRows.h"
#include "ReferenceTrace.h"
#include "TraceBuffer.h"
#include "ZoomLink.h"

#include "control/ControllerKind.h"
#include "plants/Plant.h"

#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QGridLayout;
class QLabel;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotZoomer;

namespace hsmc::ui {

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotPanel(QWidget* parent = nullptr);
    ~PlotPanel() override;

    /// Builds the default rows for a plant; ts (s) sizes the recent-window rings. Clears the data
    /// (not the reference run). truePlant: the catalogue has the true plant's signals too
    /// (u_applied, y1…, d_eff, D), for a run whose plant is not its model.
    void setPlant(std::shared_ptr<const core::Plant> plant, double ts, bool truePlant = false);
    /// Replaces the rows (ids of the plant's signal catalogue; an unknown id is left out of its
    /// row). Keeps the data: every signal is recorded whichever rows show it.
    void setRows(std::vector<PlotRow> rows);
    [[nodiscard]] const std::vector<PlotRow>& rows() const { return specs_; }
    /// The plant the rows are for (nullptr before setPlant).
    [[nodiscard]] const core::Plant* plant() const { return plant_.get(); }
    /// The signals of each row by id ("x1", "u_eq", …), as a preset's "plots" holds them; empty:
    /// the plant's default rows. An id not in the catalogue is left out; a row left with none,
    /// and a list of no rows, fall back to the defaults.
    void chooseRows(const std::vector<std::vector<std::string>>& ids);
    /// The rows' signal ids; empty when the rows are the plant's default ones.
    [[nodiscard]] std::vector<std::vector<std::string>> chosenRows() const;
    /// Every signal a row can show (the buffers' catalogue).
    [[nodiscard]] const std::vector<core::SignalInfo>& catalog() const { return buffers_[0].catalog(); }

    // ---- the reference run (PlotPanelReference.cpp) ----
    /// The run drawn now becomes the reference of both lanes; false (and the old reference kept)
    /// when nothing has run.
    bool keepReference();
    void clearReference();
    [[nodiscard]] bool hasReference() const { return !reference_[0].empty() || !reference_[1].empty(); }
    [[nodiscard]] const ReferenceTrace& reference(int lane) const { return reference_[lane]; }
    /// The reference's curves of a row and lane, and their points (0: none drawn).
    [[nodiscard]] int referenceCurves(int row, int lane) const;
    [[nodiscard]] std::size_t referencePoints(int row, int lane) const;
    /// The controllers of the two columns (names and colours); default: core's default pair.
    void setLanes(const core::ControllerKind& left, const core::ControllerKind& right);
    [[nodiscard]] QString laneName(int lane) const;
    [[nodiscard]] QColor laneColour(int lane) const;
    /// The sample period changed (the rings are resized, the data kept).
    void setSamplePeriod(double ts);
    /// Time window: the last `seconds` (> 0) or the whole run (0).
    void setWindow(double seconds);
    [[nodiscard]] double window() const { return windowSeconds_; }
    /// Both controllers in one plot per row (true) or side by side (false).
    void setOverlay(bool on);
    [[nodiscard]] bool overlay() const { return overlay_; }
    /// Larger fonts and thicker lines for a projector.
    void setPresentation(bool on);

    /// Appends one sample of a lane (0 or 1). If time went backwards (a reset that overtook the
    /// frame), that lane's data is cleared first.
    void append(int lane, const core::Sample& s);
    /// Drops all samples and parameter marks.
    void clear();
    /// An edit the simulation applied at t (s): a mark on the time axis of the columns whose lane
    /// it changed (EditMarks). While setEditHeld() says a control is held, the edits gather into
    /// one mark, drawn at releaseEdits().
    void addEdit(double t, const hsmc::core::Event& e);
    /// The values the edits start from (the marks' tooltips): call on every load and reset.
    void setEditBaseline(const core::Scenario& s);
    void setEditHeld(EditMarks::Held held) { marks_.setHeld(std::move(held)); }
    [[nodiscard]] const EditMarks::Held& editHeld() const { return marks_.held(); }
    /// The user let go of the control of a drag: its mark is drawn.
    void releaseEdits();
    /// Back to following the run after a zoom or pan.
    void resetZoom();
    /// Brings time t into view: when it lies outside the time axis shown, the axis is held (as
    /// after a pan, so the view stops following the run) at the same width centred on t.
    void showTime(double t);
    /// Something drawn over the plots changed (the data cursor): replot at the next refresh().
    void requestReplot() { dirty_ = true; }
    /// Applies the window, the y-ranges and replots (once per frame). Returns true if it replotted.
    bool refresh();

    /// The visible plots in their grid positions (for the dashboard export).
    [[nodiscard]] QList<DashboardCell> dashboardCells() const;
    /// A plot's name for people: "x₁ (rad) (HRSMC)", "u (N·m) (both)".
    [[nodiscard]] QString plotName(QwtPlot* plot) const;

    // For the tests and the status bar.
    [[nodiscard]] int rowCount() const { return static_cast<int>(rows_.size()); }
    [[nodiscard]] int positionRows() const { return positionRows_; }
    [[nodiscard]] std::size_t curvePoints(int row, int lane) const;
    [[nodiscard]] const TraceBuffer& buffer(int lane) const { return buffers_[lane]; }
    [[nodiscard]] QwtPlot* plot(int row, int column) const;
    [[nodiscard]] int markCount() const { return marks_.count(); }
    /// Edits marked in a column's lane; the marks of a column as drawn now (merged, placed).
    [[nodiscard]] int markCount(int column) const { return marks_.count(column); }
    [[nodiscard]] std::vector<EditMarks::View> markViews(int column) const { return marks_.views(column); }
    [[nodiscard]] const EditMarks& marks() const { return marks_; }
    [[nodiscard]] bool followingRun() const { return zoom_.following(); }

signals:
    /// The plots were rebuilt (new plant or rows): a context menu must be installed again.
    void plotsRebuilt();

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Row {
        std::vector<int> indices;  // signals: indices into the buffers' catalogue, one curve each per lane
        QwtPlot* plot[2] = {nullptr, nullptr};
        QwtPlotZoomer* zoomer[2] = {nullptr, nullptr};
        std::vector<QwtPlotCurve*> curves[2];  // per lane
        std::vector<QwtPlotCurve*> ghosts[2];  // the reference run's curves, per lane (under curves)
        std::vector<int> ghostSignals[2];      // the catalogue index each of them shows
    };
    QwtPlot* makePlot(int row, int column, const QString& yTitle, const QString& caption);
    void attachCurves();
    void buildGhosts();  // the reference's curves for every row (again after a new reference)
    void attachGhosts(Row& row);
    void styleGhosts();
    bool referenceRange(int lane, int signal, double x0, double x1, double& lo, double& hi) const;
    void applyStyle();
    /// The y-axis title on one line where it fits the canvas's height, else as two lines split
    /// before its unit ("s, Sₙ" over "(rad/s)"), never wrapped by Qwt in the middle of the unit.
    static void fitAxisTitle(QwtPlot* plot);
    void detectUserZoom();
    void updateHeaders();
    [[nodiscard]] bool rowRange(const Row& row, double x0, double x1, bool whole, double& lo, double& hi) const;

    std::shared_ptr<const core::Plant> plant_;
    const core::ControllerKind* lanes_[2];
    TraceBuffer buffers_[2];
    ReferenceTrace reference_[2];
    std::vector<PlotRow> specs_;
    std::vector<Row> rows_;
    EditMarks marks_;
    ZoomLink zoom_;
    int positionRows_ = 0;
    double ts_ = 1e-3;
    double windowSeconds_ = 10.0;
    bool overlay_ = false;
    bool presentation_ = false;
    bool dirty_ = true;
    QGridLayout* grid_ = nullptr;
    QLabel* header_[2] = {nullptr, nullptr};
};

}  // namespace hsmc::ui
