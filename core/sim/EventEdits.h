// SPDX-License-Identifier: MIT
#pragma once
// Edit events (sim/EventLog.h) as changes of values: what an edit event sets, applied all or
// nothing, and the other way round, the event that turns one set of values into another (the
// simulation worker records every live edit this way, so a recorded run replays exactly).
//
// The names an edit may set are listed in sim/EventLog.h.
#include "control/ControllerParams.h"
#include "sim/EventLog.h"
#include "sim/SimulationConfig.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hsmc::core {

/// Applies edit event e to the lanes' parameters (lanes = its mask) or to the simulation settings
/// (mask 0). All or nothing: on any unknown lane or name, unreadable or refused value, returns
/// why (naming the event's sample, the lane and the name) and leaves lanes and config unchanged.
/// A kick event is refused here (it is not an edit).
[[nodiscard]] std::optional<std::string> applyEdit(const Event& e, std::span<ControllerParams> lanes,
                                                   SimulationConfig& config);

/// The assignments that turn `before` into `after`: only the names whose value differs, in
/// parameterNames() order then "mismatch". Numbers in their shortest round-trip text, so applying
/// them reproduces `after` bit for bit. Both must have the same subsystem count n.
[[nodiscard]] std::vector<Assignment> diff(const ControllerParams& before, const ControllerParams& after);
/// The same for the simulation settings (names of sim/EventLog.h, fixed order).
[[nodiscard]] std::vector<Assignment> diff(const SimulationConfig& before, const SimulationConfig& after);

/// An edit in words, for a mark on a plot: "HRSMC: k = 7.25, eta = 1", "HRSMC, HRFSMC: k = 2",
/// "simulation: ts = 0.002". laneNames[i] names lane i (e.g. the controllers' display names).
[[nodiscard]] std::string describe(const Event& e, std::span<const std::string> laneNames);

}  // namespace hsmc::core
