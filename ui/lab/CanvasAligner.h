// SPDX-License-Identifier: MIT
#pragma once
// CanvasAligner: lines up the canvases of a grid of Qwt plots, so one time instant is the same
// x pixel in every row (the edit marks of a column line up) and the two columns' canvases are
// equally wide. Qwt's own answer to this (its plotmatrix example): every plot keeps a bottom axis,
// the rows above the last draw it empty (no ticks, labels or title, no height), all take the last
// row's border distances, and every left axis gets the same width (the widest one's). GUI thread
// only; the plots stay owned by their panel.
#include <vector>

class QwtPlot;

namespace hsmc::ui {

class CanvasAligner {
public:
    /// Shows the time axis of `plot` with its ticks, labels and title, or keeps it as an empty
    /// axis of no height (still laid out, so the border distances apply to the canvas).
    static void showTimeAxis(QwtPlot* plot, bool shown);
    /// rows[r][c]: the plots of the grid (a hidden one is left out). Gives every left axis the width
    /// of the widest (at least floorExtent px of tick labels) and every plot the bottom row's time
    /// axis border distances. Call after the scales were set (QwtPlot::updateAxes) and before the
    /// replot; returns true when a plot's layout had to change.
    static bool align(const std::vector<std::vector<QwtPlot*>>& rows, int floorExtent);
};

}  // namespace hsmc::ui
