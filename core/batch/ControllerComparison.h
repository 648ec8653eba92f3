// SPDX-License-Identifier: MIT
#pragma once
// The same scenario under several controllers, each on its own copy of the plant, from the same
// x0 and with the same disturbance sequence (the scenario's seed): what `hsmc-cli compare` and the
// help's comparison page show. Each controller is a run of its own, so one that falls or diverges
// stops only its own run, and every run is the one `hsmc-cli run --controller ID` makes of the
// same scenario (a lane of the scenario running ID, or lane 0 given ID when there is none).
//
// Thread use: plain functions with no shared state; progress is called on the caller's thread.
#include "batch/RunAndMeasure.h"
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

/// One controller's run of a comparison: how it ended, its metrics and its trace.
struct ComparisonRun {
    std::string controller;  ///< a ControllerKind id
    RunResult result;        ///< result.lanes holds one Metrics (empty when the run was refused)
    std::vector<double> t;   ///< s, one per published sample
    std::vector<State> x;    ///< x(t_k), controller coordinates
    std::vector<double> u;   ///< u(t_k), N·m or N
};

/// The scenario that runs `controller` for a comparison, and which of its lanes runs: the first
/// lane of s running it, else s with lane 0 given that controller (its parameters kept).
struct ComparisonLane {
    Scenario scenario;
    std::size_t lane = 0;
};
[[nodiscard]] ComparisonLane comparisonLane(const Scenario& s, std::string_view controller);

struct ComparisonOptions {
    const EventLog* events = nullptr;           ///< the scenario's events (a preset's), may be null
    const std::atomic<bool>* cancel = nullptr;  ///< when it reads true the current run stops, the rest are skipped
    /// After each run: (runs done, how many in all, the run just done).
    std::function<void(std::size_t, std::size_t, const ComparisonRun&)> progress;
};

/// Runs s under each controller in turn (ids need not be known: an unknown id is a refused run).
/// Results in the order of controllers; after a cancel the remaining ones have status Cancelled.
[[nodiscard]] std::vector<ComparisonRun> compareControllers(const Scenario& s, std::span<const std::string> controllers,
                                                            const ComparisonOptions& options = {});

}  // namespace hsmc::core
