// SPDX-License-Identifier: MIT
#pragma once
// Robustness studies: many seeded side-by-side runs of one scenario, spread over every core
// (one std::thread per core). The core stays single-threaded; each run owns its Simulator, so runs share nothing
// but the immutable scenario. Callable from any thread; blocks until every run is done.
#include "metrics/Metrics.h"
#include "sim/Scenario.h"

#include <cstdint>
#include <vector>

namespace hsmc::io {

struct MonteCarloRun {
    std::uint64_t seed = 0;
    core::Metrics lane[2];  ///< HRSMC, HRFSMC
    bool stopped = false;   ///< diverged or singular before the end
};

struct MonteCarloSummary {
    std::vector<MonteCarloRun> runs;  ///< in seed order
    int stoppedRuns = 0;
};

/// Runs `runs` side-by-side simulations of s with seeds firstSeed, firstSeed + 1, …
[[nodiscard]] MonteCarloSummary runMonteCarlo(const core::Scenario& s, int runs, std::uint64_t firstSeed = 1);

}  // namespace hsmc::io
