// SPDX-License-Identifier: MIT
#include "batch/Batch.h"

#include "batch/BatchPath.h"

namespace hsmc::core {

std::vector<RunResult> runBatch(std::span<const Scenario> scenarios, const BatchOptions& options)
{
    return runBatchOn(scenarios, options, BatchPath::Auto);
}

std::vector<Scenario> seedSweep(const Scenario& s, std::size_t runs, std::uint64_t firstSeed)
{
    std::vector<Scenario> out(runs, s);
    for (std::size_t i = 0; i < runs; ++i) out[i].sim.seed = firstSeed + i;
    return out;
}

}  // namespace hsmc::core
