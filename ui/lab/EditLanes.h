// SPDX-License-Identifier: MIT
#pragma once
// EditLanes: which lanes an applied edit changes for real. An edit event names the lanes it was
// sent to (its mask), but a controller does not read every parameter: HRSMC's constant eta is
// not read by HRFSMC (its switching gain is the fuzzy eta(S_n)), and HRFSMC's fuzzy block (k1,
// s_scale, the peaks p1..p7 and centres y1..y7) is not read by HRSMC. The edit marks and the live
// metrics ("since the last edit") follow the lanes an edit changed, not the lanes it was sent to.
// The simulation settings (mask 0) and a kick change every lane.
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QString>

#include <cstdint>
#include <string_view>

namespace hsmc::ui {

/// Whether a controller reads a parameter is core's rule: core::controllerReads (ControllerParams.h).
/// The lanes (bit i = lane i of s) whose behaviour e changes.
[[nodiscard]] std::uint32_t changedLanes(const core::Event& e, const core::Scenario& s);
/// A parameter's name as the parameter panel writes it: "c₁", "λ₁", "η", "d̄₂", "k₁", "S_scale",
/// "p₃", "Ts", "A"; a name it does not know as it is.
[[nodiscard]] QString parameterSymbol(const QString& name);

}  // namespace hsmc::ui
