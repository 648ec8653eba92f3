// SPDX-License-Identifier: MIT
#pragma once
// The commands SimulationWorker's owner sends to the simulation thread (sim/SimulationWorker.h
// has the thread model). Each carries a complete value, never a delta, so applying only the latest
// of a burst gives the same result as applying all of them — which is what coalesce() does.
#include "sim/EventLog.h"
#include "sim/Scenario.h"
#include "sim/SimulationConfig.h"
#include "sim/SimulationWorker.h"

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

namespace hsmc::core {

struct LoadCmd {
    Scenario scenario;
    std::uint64_t epoch;  ///< the owner's number for the run it starts
};
/// Load, then re-run as fast as possible through events up to the sample at t = until, then
/// pause (or run on, when resume): "continue from here" of the lab's replay.
struct ReplayCmd {
    Scenario scenario;
    EventLog events;
    double until;
    bool resume;
    std::uint64_t epoch;
};
struct RunCmd {};
struct PauseCmd {};
struct StepCmd {};
struct ResetCmd {
    std::uint64_t epoch;
};
struct RateCmd {
    double rate;
};
struct DurationCmd {
    std::optional<double> seconds;
};
struct ParamsCmd {
    SimulationWorker::LaneParams lanes;
};
struct ConfigCmd {
    SimulationConfig config;
};
struct TruthCmd {
    TruePlant truth;
};
/// A kick (sim/KickPulse.h) of every lane at the next step boundary. Not a value but an event:
/// two kicks are two pushes, so it is never folded into another.
struct KickCmd {
    int joint;
    double size;
    double duration;
};
using WorkerCommand = std::variant<LoadCmd, ReplayCmd, RunCmd, PauseCmd, StepCmd, ResetCmd, RateCmd, DurationCmd,
                                   ParamsCmd, ConfigCmd, TruthCmd, KickCmd>;

/// Latest value wins: folds c into a not-yet-drained command of the same kind in pending (for
/// parameters, lane by lane), as long as no command whose order matters (load, run, pause, step,
/// reset) lies between them. A kick is always appended. Returns false when c must be appended instead.
[[nodiscard]] inline bool coalesce(std::vector<WorkerCommand>& pending, WorkerCommand& c)
{
    if (std::holds_alternative<KickCmd>(c)) return false;
    for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
        const bool ordered = std::holds_alternative<LoadCmd>(*it) || std::holds_alternative<ReplayCmd>(*it) ||
                             std::holds_alternative<RunCmd>(*it) || std::holds_alternative<PauseCmd>(*it) ||
                             std::holds_alternative<StepCmd>(*it) || std::holds_alternative<ResetCmd>(*it);
        if (ordered) return false;
        if (it->index() != c.index()) continue;
        if (auto* p = std::get_if<ParamsCmd>(&c)) {
            // Lane by lane: the lanes this edit sets replace theirs, the others stay.
            auto& older = std::get<ParamsCmd>(*it).lanes;
            for (std::size_t lane = 0; lane < older.size(); ++lane)
                if (p->lanes[lane]) older[lane] = std::move(p->lanes[lane]);
            return true;
        }
        *it = std::move(c);
        return true;
    }
    return false;
}

}  // namespace hsmc::core
