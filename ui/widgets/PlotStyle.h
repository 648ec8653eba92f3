// SPDX-License-Identifier: MIT
#pragma once
// How the lab's Qwt plots look, in one place: the canvas (white, a 1 px box frame, no backing
// store), the grid, and the pen of a signal's curve. The live plots (PlotPanel) and the fuzzy
// editor use it; a figure for print may add to it (minor grid lines, fonts) but starts here.
// GUI thread only.
#include "sim/Signals.h"

#include <QColor>
#include <QPen>

class QwtPlot;
class QwtPlotGrid;

namespace hsmc::ui {

struct PlotLook {
    /// Colour of the canvas frame; invalid: the widget palette's (dark ink).
    QColor frame;
    /// Colour of the major grid lines.
    QColor grid;
    /// Minor grid lines on the time axis as well.
    bool minorX = false;
};

/// The lab's default look: a light grey frame, the palette's grid.
[[nodiscard]] PlotLook defaultPlotLook();

/// Styles plot: white canvas with a 1 px frame, no Qwt backing store (every replot repaints the
/// whole canvas, so the extra pixmap only costs), no automatic replot, and a grid (returned,
/// attached to plot).
QwtPlotGrid* stylePlot(QwtPlot* plot, const PlotLook& look);

/// The pen of a signal's curve in its lane's colour. Subsystem surfaces s_i are thinner,
/// lighter and dashed (a different dash per i) so S_n — what the law drives to zero — stands
/// out; `presentation` draws thicker lines for a projector. Lines stay 1 px on screen otherwise:
/// wider ones go through Qt's general stroker, about 2.5× the paint time of a dashboard.
[[nodiscard]] QPen signalPen(const core::SignalInfo& signal, const QColor& lane, bool presentation);
/// The same for the `nth` (0, 1, …) curve of a row that is not a surface s_i: the first as
/// above, the others darker or lighter and dashed, dotted, …, so a chosen row of several signals
/// ("u, u_eq") tells them apart in one lane's colour.
[[nodiscard]] QPen signalPen(const core::SignalInfo& signal, const QColor& lane, bool presentation, int nth);

/// The pen of a reference run's curve (the "ghost" under the live one): the lane's colour washed
/// towards white and wider than the live line, solid, so it reads as a pale band the live curve
/// runs over — on a projector too, where it is wider still. The s_i keep their dashes.
[[nodiscard]] QPen referencePen(const core::SignalInfo& signal, const QColor& lane, bool presentation);

}  // namespace hsmc::ui
