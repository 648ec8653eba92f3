// SPDX-License-Identifier: MIT
#pragma once
// The words and numbers the Robustness window shows for a study's cells: a variable's label, a
// run's status, a cell's tool tip. GUI thread or any: plain functions.
#include "study/StudyRunner.h"

#include <QString>

#include <string_view>

namespace hsmc::ui {

/// "c₁ (slope of s₁) [1/s]", or the bare name when the plant does not list it.
[[nodiscard]] QString variableTitle(const std::string& plantId, const std::string& name);
/// "finished", "diverged", "fell", "singular", "refused", "cancelled" (the runs table's words).
[[nodiscard]] QString statusId(core::RunStatus status);
/// A metric's value for people: "1.23 s", "—" for NaN, "yes"/"no" for success.
[[nodiscard]] QString metricText(core::StudyMetric metric, double value);
/// The cell's values and every lane's status and metrics, as rich text for a tool tip.
[[nodiscard]] QString cellToolTip(const core::StudySpec& spec, const core::CellResult& cell);

}  // namespace hsmc::ui
