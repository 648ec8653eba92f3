// SPDX-License-Identifier: MIT
#pragma once
// PlotPanel: the grid of live Qwt plots. Rows are the plant's positions (x1, x3 and, for the cart
// double pendulum, x5), the control effort u and the sliding surfaces (s_i and S_n); columns are
// HRSMC | HRFSMC, or one column with both controllers overlaid.
//
// GUI thread only. The panel owns one TraceBuffer per controller; the lab window appends the
// samples it drains from the bridge and calls refresh() once per frame, which sets the shared
// time window, gives both columns of a row the same y-range and replots each plot once. No
// signal is emitted per sample.
//
// Mouse: drag a rectangle to zoom (right click: back), middle-drag to pan, wheel to magnify. A
// zoom or pan in one plot moves the time axis of every plot and the y-axis of its row partner;
// resetZoom() returns to following the run.
#include "TraceBuffer.h"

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
class QwtPlotMarker;
class QwtPlotZoomer;

namespace hsmc::ui {

inline const QColor kHrsmcColour{0x1f, 0x77, 0xb4};
inline const QColor kHrfsmcColour{0xff, 0x7f, 0x0e};

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotPanel(QWidget* parent = nullptr);
    ~PlotPanel() override;

    /// Builds the rows for a plant; ts (s) sizes the recent-window rings. Clears the data.
    void setPlant(std::shared_ptr<const core::Plant> plant, double ts);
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

    /// Appends one sample of a lane (0 HRSMC, 1 HRFSMC). If time went backwards (a reset that
    /// overtook the frame), that lane's data is cleared first.
    void append(int lane, const core::Sample& s);
    /// Drops all samples and parameter marks.
    void clear();
    /// A vertical mark on the time axis at t (s) labelled `what`. Marks with the same label
    /// within 0.3 s of each other (a slider drag) collapse into one.
    void addMark(double t, const QString& what);
    /// Back to following the run after a zoom or pan.
    void resetZoom();
    /// Applies the window, the y-ranges and replots (once per frame). Returns true if it replotted.
    bool refresh();

    // For the tests and the status bar.
    [[nodiscard]] int rowCount() const { return static_cast<int>(rows_.size()); }
    [[nodiscard]] int positionRows() const { return positionRows_; }
    [[nodiscard]] std::size_t curvePoints(int row, int lane) const;
    [[nodiscard]] const TraceBuffer& buffer(int lane) const { return buffers_[lane]; }
    [[nodiscard]] QwtPlot* plot(int row, int column) const;
    [[nodiscard]] int markCount() const { return static_cast<int>(marks_.size()); }
    [[nodiscard]] bool followingRun() const { return !frozenX_; }

private:
    struct Row {
        std::vector<Channel> channels;  // curves in this row, per lane
        QwtPlot* plot[2] = {nullptr, nullptr};
        QwtPlotZoomer* zoomer[2] = {nullptr, nullptr};
        std::vector<QwtPlotCurve*> curves[2];  // per lane
        double lastY0 = 0.0, lastY1 = 1.0;     // the y-range the panel set last
        bool userY = false;                    // zoomed or panned by the user
        double userY0 = 0.0, userY1 = 1.0;
    };
    struct Mark {
        double t;
        QString what;
        std::vector<QwtPlotMarker*> markers;
    };
    QwtPlot* makePlot(int row, int column, const QString& yTitle, const QString& caption);
    void attachCurves();
    void applyStyle();
    void detectUserZoom();
    void updateHeaders();

    std::shared_ptr<const core::Plant> plant_;
    TraceBuffer buffers_[2];
    std::vector<Row> rows_;
    std::vector<Mark> marks_;
    int positionRows_ = 0;
    double ts_ = 1e-3;
    double windowSeconds_ = 10.0;
    bool overlay_ = false;
    bool presentation_ = false;
    bool dirty_ = true;
    bool frozenX_ = false;
    bool scalesSet_ = false;  // refresh() has set every plot's scales at least once
    double frozenX0_ = 0.0, frozenX1_ = 1.0;
    double lastX0_ = 0.0, lastX1_ = 1.0;
    QGridLayout* grid_ = nullptr;
    QLabel* header_[2] = {nullptr, nullptr};
};

}  // namespace hsmc::ui
