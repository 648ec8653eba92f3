// SPDX-License-Identifier: MIT
#pragma once
// The rows of the plot panel as data: a row is a list of signal ids of the plant's catalogue
// (core/sim/Signals.h) with an axis title and a caption. The default rows are the plant's
// positions (x1, x3 and, for the cart, x5), the control effort u and the sliding surfaces (s_i
// and S_n); any other list of the catalogue's ids (u's parts, eta, d_i, …) makes a row too.
#include "plants/Plant.h"
#include "sim/Signals.h"

#include <QString>

#include <string>
#include <vector>

namespace hsmc::ui {

struct PlotRow {
    std::vector<std::string> signalIds;  ///< catalogue ids, drawn in this order ("x1", "u", "s1", "Sn")
    QString yTitle;                      ///< the y axis, with its unit: "x₁ (rad)"
    QString caption;                     ///< top-left in the canvas: "x1 = q1 − π/2 (link 1 from upright)"
};

/// The lab's default rows for a plant: one per position x_{2i−1}, then u, then s_1..s_n and S_n.
[[nodiscard]] std::vector<PlotRow> defaultPlotRows(const core::Plant& plant);

/// A row showing the signals `ids` of catalog (an id not in it is left out): the default row's
/// titles when ids are one of the plant's default rows, else the signals' symbols over their
/// unit when they share one ("u, u_eq (N·m)"), "SI" when they do not.
[[nodiscard]] PlotRow plotRowFor(const std::vector<std::string>& ids, const core::Plant& plant,
                                 const std::vector<core::SignalInfo>& catalog);
/// The row that shows the effective mismatch d_eff against the bound D the law assumes (the
/// lab adds it under the default rows when a scenario's plant is not its model).
[[nodiscard]] PlotRow mismatchRow(const core::Plant& plant);

/// A signal's short name on a plot: "x₁", "u", "s₂", "Sₙ", "S₁", "η", "d₁", "u_eq".
[[nodiscard]] QString signalSymbol(const core::SignalInfo& signal);

/// Whether a row shows positions only (the rows above u).
[[nodiscard]] bool isPositionRow(const PlotRow& row, const std::vector<core::SignalInfo>& catalog);

}  // namespace hsmc::ui
