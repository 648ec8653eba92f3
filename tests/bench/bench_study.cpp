// SPDX-License-Identifier: MIT
// Robustness studies through the study runner on every core: a 64 × 64 map of the Pendubot's
// gains (c1 × k) and one of its initial states (x1(0) × x3(0)), each cell both controllers for
// the paper's 5 s. Names are fixed so results compare over time; the "lane_runs" counter is the
// number of single-lane runs, "success" the fraction of them that succeeded and "sim_s" the
// simulated seconds (runs that stop early count up to their stop).
#include "BenchCommon.h"

#include "study/StudyRunner.h"

#include <numeric>

namespace {

using namespace hsmc;

void runStudy(benchmark::State& st, const core::StudySpec& s)
{
    std::vector<std::size_t> cells(core::cellCount(s));
    std::iota(cells.begin(), cells.end(), std::size_t{0});
    double successes = 0.0, lanes = 0.0, simulated = 0.0;
    for (auto _ : st) {
        const std::vector<core::CellResult> r = core::runCells(s, cells, {});
        successes = lanes = simulated = 0.0;
        for (const core::CellResult& c : r)
            for (const core::LaneOutcome& o : c.lanes) {
                successes += o.success;
                lanes += 1.0;
                simulated += o.tEnd;
            }
        benchmark::DoNotOptimize(successes);
    }
    st.counters["lane_runs"] = lanes;
    st.counters["success"] = lanes > 0.0 ? successes / lanes : 0.0;
    st.counters["sim_s"] = simulated;  // a lane that fell or diverged stopped at its tEnd
}

void BM_StudyGains(benchmark::State& st)
{
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.axes = {{"c1", 4.5, 7.0, 64}, {"k", 1.0, 8.0, 64}};
    s.perCellSeed = true;
    runStudy(st, s);
}

void BM_StudyRegionOfAttraction(benchmark::State& st)
{
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.axes = {{"x0.1", -0.2, 0.2, 64}, {"x0.3", -0.2, 0.2, 64}};
    runStudy(st, s);
}

}  // namespace

BENCHMARK(BM_StudyGains)
    ->Name("BM_Study/pendubot/gains-64x64")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_StudyRegionOfAttraction)
    ->Name("BM_Study/pendubot/roa-64x64")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
