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
#include "sim/TruePlant.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

/// Applies edit event e to the lanes' parameters (lanes = its mask) or to the simulation settings
/// (mask 0). All or nothing: on any unknown lane or name, unreadable or refused value, returns
/// why (naming the event's sample, the lane and the name) and leaves lanes and config unchanged.
/// A kick event is refused here (it is not an edit).
/// The true-plant names of a mask-0 event (sim/EventLog.h) set truth; their ranges are judged by
/// core::validate(TruePlant, Plant), which needs the plant (Simulator::apply calls it).
[[nodiscard]] std::optional<std::string> applyEdit(const Event& e, std::span<ControllerParams> lanes,
                                                   SimulationConfig& config, TruePlant& truth);
/// The same without a true plant: its names are read (a bad value is refused) and dropped.
[[nodiscard]] std::optional<std::string> applyEdit(const Event& e, std::span<ControllerParams> lanes,
                                                   SimulationConfig& config);

/// The assignments that turn `before` into `after`: only the names whose value differs, in
/// parameterNames() order then "mismatch". Numbers in their shortest round-trip text, so applying
/// them reproduces `after` bit for bit. Both must have the same subsystem count n.
[[nodiscard]] std::vector<Assignment> diff(const ControllerParams& before, const ControllerParams& after);
/// The same for the simulation settings (names of sim/EventLog.h, fixed order).
[[nodiscard]] std::vector<Assignment> diff(const SimulationConfig& before, const SimulationConfig& after);
/// The same for the true plant (its names of sim/EventLog.h: err.<parameter>, fric.v<i>, …).
[[nodiscard]] std::vector<Assignment> diff(const TruePlant& before, const TruePlant& after);

/// The value of a true-plant name (sim/EventLog.h) in t, in an event's text ("0.1", "quantised");
/// "0" for an error t does not list, "?" for a name that is not one.
[[nodiscard]] std::string valueOf(const TruePlant& t, std::string_view name);
/// The same for a simulation setting (ts, substeps, …, in the text diff writes); "?" for a name
/// that is not one.
[[nodiscard]] std::string valueOf(const SimulationConfig& c, std::string_view name);

/// An edit in words, for a mark on a plot: "HRSMC: k = 7.25, eta = 1", "HRSMC, HRFSMC: k = 2",
/// "simulation: ts = 0.002". laneNames[i] names lane i (e.g. the controllers' display names).
[[nodiscard]] std::string describe(const Event& e, std::span<const std::string> laneNames);

}  // namespace hsmc::core
