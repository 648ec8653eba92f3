// SPDX-License-Identifier: MIT
#include "MonteCarlo.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace hsmc::io {

namespace {
MonteCarloRun runOne(const core::Scenario& s, std::uint64_t seed)
{
    core::Scenario mine = s;
    mine.sim.seed = seed;
    core::Simulator sim = core::makeSimulator(mine);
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
}
}  // namespace

MonteCarloSummary runMonteCarlo(const core::Scenario& s, int runs, std::uint64_t firstSeed)
{
    MonteCarloSummary summary;
    summary.runs.resize(static_cast<std::size_t>(std::max(runs, 0)));
    // One worker per core pulling run indices from an atomic counter: each run writes only its
    // own slot, and join() publishes them all. (Plain std::thread rather than QtConcurrent:
    // ThreadSanitizer can see its synchronisation, so the threads test stays meaningful.)
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < summary.runs.size(); i = next++) summary.runs[i] = runOne(s, firstSeed + i);
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const auto count = static_cast<unsigned>(std::min<std::size_t>(cores, summary.runs.size()));
    std::vector<std::thread> pool;
    pool.reserve(count);
    for (unsigned t = 1; t < count; ++t) pool.emplace_back(worker);
    if (count > 0) worker();  // the calling thread works too
    for (auto& t : pool) t.join();
    for (const auto& r : summary.runs) summary.stoppedRuns += r.stopped ? 1 : 0;
    return summary;
}

}  // namespace hsmc::io
