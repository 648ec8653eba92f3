// SPDX-License-Identifier: MIT
#pragma once
// One run of a scenario, measured: the loop the CLI, the paper's reproduction and every batch
// (Monte-Carlo studies, robustness sweeps, tuning) share. Builds the simulator, applies the event
// log as it goes (so a recorded run replays bit for bit), feeds each selected lane's samples to a
// MetricsAccumulator and, when given, to a per-sample sink, and says how the run ended.
//
// Thread use: a plain function with no shared state; any number may run at once on different
// threads (the batch runner does), each on its own scenario.
#include "metrics/MetricsAccumulator.h"
#include "sim/EventLog.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"
#include "sim/Simulator.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace hsmc::core {

/// How one run ended and what it measured.
struct RunResult {
    /// Running: it reached the scenario's duration. Otherwise why it stopped (Diverged, Fell,
    /// Singular, Refused: an invalid scenario or an event that could not be applied, Cancelled).
    RunStatus status = RunStatus::Running;
    std::string message;         ///< why it stopped, for people; empty when it finished
    double tEnd = 0.0;           ///< t of the last sample published, s (0 when none was)
    std::uint64_t samples = 0;   ///< rows published per lane
    std::vector<Metrics> lanes;  ///< one per selected lane, in scenario lane order
    [[nodiscard]] bool finished() const { return status == RunStatus::Running; }
};

/// Every lane of the scenario.
inline constexpr std::uint32_t kAllLanes = ~std::uint32_t{0};

struct RunOptions {
    /// Which of the scenario's lanes run: bit i = lane i (kAllLanes: every lane). A lane not
    /// selected is not simulated at all.
    std::uint32_t lanes = kAllLanes;
    /// Edits to apply as the run goes; lane masks refer to the scenario's lanes. May be null.
    const EventLog* events = nullptr;
    /// Called with sample k of every selected lane (in scenario lane order) as it is published.
    std::function<void(std::uint64_t k, std::span<const Sample> rows)> sink;
    /// Read before the run and every 1024 samples; when it reads true the run stops with status
    /// Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

/// Runs s to its duration (rows t = 0, Ts, …, duration) or until it stops. Never throws for a
/// bad scenario or event: that is a result with status Refused and the reason.
[[nodiscard]] RunResult runAndMeasure(const Scenario& s, const RunOptions& options = {});

}  // namespace hsmc::core
