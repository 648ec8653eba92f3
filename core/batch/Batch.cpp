// SPDX-License-Identifier: MIT
#include "batch/Batch.h"

#include <algorithm>
#include <mutex>
#include <thread>

namespace hsmc::core {

std::vector<RunResult> runBatch(std::span<const Scenario> scenarios, const BatchOptions& options)
{
    std::vector<RunResult> results(scenarios.size());
    // Workers pull item indices from an atomic counter; each writes only its own slot, and join()
    // publishes them all to the caller. (Plain std::thread: ThreadSanitizer sees its
    // synchronisation, so the threads test stays meaningful.)
    std::atomic<std::size_t> next{0};
    std::mutex progressMutex;
    std::size_t done = 0;
    RunOptions runOptions;
    runOptions.lanes = options.lanes;
    runOptions.cancel = options.cancel;
    auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
    auto worker = [&] {
        for (std::size_t i = next++; i < scenarios.size(); i = next++) {
            if (cancelled()) {
                results[i].status = RunStatus::Cancelled;
                results[i].message = "cancelled before it started";
            } else {
                results[i] = runAndMeasure(scenarios[i], runOptions);
            }
            if (options.progress) {
                std::lock_guard lock(progressMutex);
                options.progress(++done, scenarios.size());
            }
        }
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned wanted = options.threads > 0 ? static_cast<unsigned>(options.threads) : cores;
    const auto count = static_cast<unsigned>(std::min<std::size_t>(wanted, scenarios.size()));
    std::vector<std::thread> pool;
    pool.reserve(count);
    for (unsigned t = 1; t < count; ++t) pool.emplace_back(worker);
    if (count > 0) worker();  // the calling thread works too
    for (auto& t : pool) t.join();
    return results;
}

std::vector<Scenario> seedSweep(const Scenario& s, std::size_t runs, std::uint64_t firstSeed)
{
    std::vector<Scenario> out(runs, s);
    for (std::size_t i = 0; i < runs; ++i) out[i].sim.seed = firstSeed + i;
    return out;
}

}  // namespace hsmc::core
