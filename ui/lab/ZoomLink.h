// SPDX-License-Identifier: MIT
#pragma once
// ZoomLink: the plot panel's rule for zooming — a zoom or pan in any plot moves the time axis of
// every plot and the y-axis of its row partner, and the panel stops following the run until
// resume(). It holds no widget: the panel tells it the ranges it set (setX, setY) and what each
// plot shows now (observe); whatever differs from what the panel set was the user's zoomer,
// panner or magnifier. GUI thread only.
#include <utility>
#include <vector>

namespace hsmc::ui {

class ZoomLink {
public:
    /// New rows: follow the run, no range set yet.
    void setRows(int rows);
    /// Back to following the run (the time axis scrolls, every row's y-range is automatic).
    void resume();
    /// Holds the time axis at [x0, x1] (as a user pan would), e.g. to show a replayed time.
    void hold(double x0, double x1)
    {
        frozenX_ = true;
        frozenX0_ = x0;
        frozenX1_ = x1;
    }

    /// What a plot of `row` shows now. Returns true when it was a user zoom or pan (the link then
    /// holds that x-range for every plot and that y-range for the row). Ignored until the panel
    /// has set the ranges once (armed()).
    bool observe(int row, double x0, double x1, double y0, double y1);

    /// The time axis for this frame: the held range after a zoom, else the last `window` seconds
    /// ending at tLast (at least [0, window]), or the whole run [0, max(tLast, 1)] when window ≤ 0.
    [[nodiscard]] std::pair<double, double> xRange(double tLast, double window) const;
    [[nodiscard]] bool following() const { return !frozenX_; }
    /// The user's y-range of a row, when it has one.
    [[nodiscard]] bool userY(int row) const { return rows_.at(row).user; }
    [[nodiscard]] std::pair<double, double> yRange(int row) const;
    /// The y-range the panel set last for a row (the automatic one when not zoomed).
    [[nodiscard]] std::pair<double, double> lastY(int row) const { return {rows_.at(row).y0, rows_.at(row).y1}; }

    /// The ranges the panel set this frame.
    void setX(double x0, double x1);
    void setY(int row, double y0, double y1);
    [[nodiscard]] bool armed() const { return armed_; }
    [[nodiscard]] int rows() const { return static_cast<int>(rows_.size()); }

private:
    struct Row {
        double y0 = 0.0, y1 = 1.0;  // the y-range the panel set last
        bool user = false;          // zoomed or panned by the user
        double userY0 = 0.0, userY1 = 1.0;
    };
    std::vector<Row> rows_;
    bool frozenX_ = false;
    double frozenX0_ = 0.0, frozenX1_ = 1.0;
    double lastX0_ = 0.0, lastX1_ = 1.0;
    bool armed_ = false;
};

}  // namespace hsmc::ui
