// SPDX-License-Identifier: MIT
#include "batch/RunAndMeasure.h"

#include "model/Format.h"

#include <exception>
#include <optional>

namespace hsmc::core {

namespace {

constexpr std::uint64_t kCancelPoll = 1024;  // samples between two looks at the cancel token

RunResult refused(std::string why)
{
    RunResult r;
    r.status = RunStatus::Refused;
    r.message = std::move(why);
    return r;
}

}  // namespace

RunResult runAndMeasure(const Scenario& s, const RunOptions& options)
{
    if (auto why = validate(s)) return refused(*why);
    // The selected lanes, as a scenario of their own: lane i of the run is lane pick[i] of s.
    Scenario run = s;
    run.lanes.clear();
    std::vector<std::size_t> pick;
    for (std::size_t i = 0; i < s.lanes.size(); ++i) {
        if (i < 32 && !(options.lanes & (1u << i))) continue;
        pick.push_back(i);
        run.lanes.push_back(s.lanes[i]);
    }
    if (pick.empty()) return refused("no lane selected: the scenario has " + num(static_cast<int>(s.lanes.size())));

    // Event masks name the scenario's lanes; renumber them for the lanes that run. An edit of only
    // lanes that do not run changes nothing here and is dropped.
    std::optional<EventLog> remapped;
    const EventLog* events = options.events;
    if (events && pick.size() != s.lanes.size()) {
        remapped.emplace();
        for (const Event& e : events->events()) {
            Event mine = e;
            if (e.kind == EventKind::Edit && e.lanes != 0) {
                std::uint32_t mask = 0;
                for (std::size_t i = 0; i < pick.size(); ++i)
                    if (pick[i] < 32 && (e.lanes & (1u << pick[i]))) mask |= 1u << i;
                // Lanes past the scenario's are kept in the mask (shifted past the run's lanes) so
                // that the simulator refuses them as it would in a full run.
                const std::uint32_t known = s.lanes.size() >= 32 ? kAllLanes : (1u << s.lanes.size()) - 1u;
                if (e.lanes & ~known) mask |= 1u << pick.size();
                if (mask == 0) continue;
                mine.lanes = mask;
            }
            remapped->add(std::move(mine));
        }
        events = &*remapped;
    }

    RunResult r;
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
        // Cancelled before it began: not a sample run.
        r.status = RunStatus::Cancelled;
        r.message = "cancelled before it started";
        return r;
    }
    try {
        Simulator sim = makeSimulator(run);
        const int states = sim.plant().states();
        std::vector<MetricsAccumulator> acc(pick.size(), MetricsAccumulator(states, run.sim.ts));
        bool cancelled = false;
        sim.run(
            run.duration,
            [&](std::uint64_t k, std::span<const Sample> rows) {
                for (std::size_t i = 0; i < rows.size(); ++i) acc[i].add(rows[i]);
                if (options.sink) options.sink(k, rows);
                r.tEnd = rows[0].t;
                ++r.samples;
                if (options.cancel && r.samples % kCancelPoll == 0 && options.cancel->load(std::memory_order_relaxed)) {
                    cancelled = true;
                    return false;
                }
                return true;
            },
            events);
        r.status = cancelled ? RunStatus::Cancelled : sim.status();
        r.message = cancelled ? std::string("cancelled at t = ") + num(r.tEnd) + " s" : sim.message();
        // A run that stopped early settled nothing: its settling times are "not settled".
        if (r.status != RunStatus::Running)
            for (auto& a : acc) a.markStopped();
        r.lanes.reserve(acc.size());
        for (const auto& a : acc) r.lanes.push_back(a.result());
    } catch (const std::exception& e) {
        // validate() passed, so this is an inconsistency inside the core; report, never throw.
        return refused(e.what());
    }
    return r;
}

}  // namespace hsmc::core
