#include "MonteCarlo.h"

#include <QtConcurrent/QtConcurrentMap>

#include <numeric>

namespace hsmc::io {

MonteCarloSummary runMonteCarlo(const core::Scenario& s, int runs, std::uint64_t firstSeed)
{
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(std::max(runs, 0)));
    std::iota(seeds.begin(), seeds.end(), firstSeed);
    auto one = [&s](std::uint64_t seed) {
        core::Scenario mine = s;
        mine.sim.seed = seed;
        core::Simulator sim = core::makeSideBySide(mine);
        const int states = sim.plant().states();
        core::MetricsAccumulator a(states, mine.sim.ts), b(states, mine.sim.ts);
        sim.run(mine.duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
            a.add(rows[0]);
            b.add(rows[1]);
        });
        MonteCarloRun r;
        r.seed = seed;
        r.lane[0] = a.result();
        r.lane[1] = b.result();
        r.stopped = sim.status() != core::RunStatus::Running;
        return r;
    };
    MonteCarloSummary summary;
    summary.runs = QtConcurrent::blockingMapped<std::vector<MonteCarloRun>>(seeds, one);
    for (const auto& r : summary.runs) summary.stoppedRuns += r.stopped ? 1 : 0;
    return summary;
}

}  // namespace hsmc::io
