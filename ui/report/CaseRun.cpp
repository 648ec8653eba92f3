// SPDX-License-Identifier: MIT
#include "CaseRun.h"

#include "batch/RunAndMeasure.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace hsmc::report {

namespace {
bool cancelled(const std::atomic<bool>* cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}
}  // namespace

void runCase(CaseRun& run, const std::atomic<bool>* cancel)
{
    run.finished = false;
    run.stopped.clear();
    run.metrics.clear();
    const std::size_t lanes = run.scenario.lanes.size();
    run.lanes.assign(run.keepTrace ? lanes : 0, {});
    // core's one measured run (the CLI's and the batches' too); the trace through its sink.
    core::RunOptions options;
    options.cancel = cancel;  // read every 1024 samples (about 1 s of simulated time at Ts = 1 ms)
    if (run.keepTrace) {
        const double rows = std::floor(run.scenario.duration / run.scenario.sim.ts) + 1.0;
        if (rows > 0.0 && rows < 1e8)
            for (auto& l : run.lanes) l.reserve(static_cast<std::size_t>(rows));
        options.sink = [&run](std::uint64_t, std::span<const core::Sample> rowsOfLanes) {
            for (std::size_t i = 0; i < rowsOfLanes.size(); ++i) run.lanes[i].push_back(rowsOfLanes[i]);
        };
    }
    const core::RunResult result = core::runAndMeasure(run.scenario, options);
    if (result.status == core::RunStatus::Cancelled) return;
    run.metrics = result.lanes;
    if (!result.finished()) run.stopped = result.message;
    run.finished = true;
}

bool runCases(std::span<CaseRun> cases, const CaseRunOptions& options)
{
    // One worker per thread pulling case indices from an atomic counter (as the Monte-Carlo
    // runner does): each case writes only its own slot, and join() publishes them all.
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex progressMutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < cases.size(); i = next++) {
            if (cancelled(options.cancel)) return;
            runCase(cases[i], options.cancel);
            if (!cases[i].finished) return;
            const std::lock_guard lock(progressMutex);
            ++done;
            if (options.progress) options.progress(done, cases.size(), i);
        }
    };
    const unsigned wanted = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                                : std::max(1u, std::thread::hardware_concurrency());
    const auto count = static_cast<unsigned>(std::min<std::size_t>(wanted, cases.size()));
    std::vector<std::thread> pool;
    pool.reserve(count);
    for (unsigned t = 1; t < count; ++t) pool.emplace_back(worker);
    if (count > 0) worker();
    for (auto& t : pool) t.join();
    return std::all_of(cases.begin(), cases.end(), [](const CaseRun& c) { return c.finished; });
}

}  // namespace hsmc::report
