// SPDX-License-Identifier: MIT
#include "batch/ControllerComparison.h"

namespace hsmc::core {

ComparisonLane comparisonLane(const Scenario& s, std::string_view controller)
{
    ComparisonLane out{s, 0};
    if (const auto lane = findLane(s, controller)) {
        out.lane = *lane;
    } else if (!out.scenario.lanes.empty()) {
        out.scenario.lanes.front().controller = std::string(controller);
    }
    return out;
}

std::vector<ComparisonRun> compareControllers(const Scenario& s, std::span<const std::string> controllers,
                                              const ComparisonOptions& options)
{
    std::vector<ComparisonRun> runs;
    runs.reserve(controllers.size());
    for (std::size_t i = 0; i < controllers.size(); ++i) {
        ComparisonRun run;
        run.controller = controllers[i];
        if (options.cancel && options.cancel->load()) {
            run.result.status = RunStatus::Cancelled;
            run.result.message = "cancelled";
            runs.push_back(std::move(run));
            continue;
        }
        const ComparisonLane picked = comparisonLane(s, run.controller);
        RunOptions o;
        o.lanes = 1u << picked.lane;
        o.events = options.events;
        o.cancel = options.cancel;
        o.sink = [&run](std::uint64_t, std::span<const Sample> rows) {
            run.t.push_back(rows[0].t);
            run.x.push_back(rows[0].x);
            run.u.push_back(rows[0].control.u);
        };
        run.result = runAndMeasure(picked.scenario, o);
        runs.push_back(std::move(run));
        if (options.progress) options.progress(i + 1, controllers.size(), runs.back());
    }
    return runs;
}

}  // namespace hsmc::core
