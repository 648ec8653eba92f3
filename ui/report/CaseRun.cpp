#include "CaseRun.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace hsmc::report {

namespace {
// How many control samples run between two looks at the cancel token: 0.25 s of simulated time
// at Ts = 1 ms, well under a millisecond of work.
constexpr std::uint64_t kCancelCheckEvery = 256;

bool cancelled(const std::atomic<bool>* cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}
}  // namespace

void runCase(CaseRun& run, const std::atomic<bool>* cancel)
{
    run.finished = false;
    run.stopped.clear();
    try {
        core::Simulator sim = core::makeSimulator(run.scenario);
        const std::size_t lanes = sim.lanes();
        const double ts = run.scenario.sim.ts;
        const auto last = static_cast<std::uint64_t>(std::llround(run.scenario.duration / ts));
        std::vector<core::MetricsAccumulator> acc(lanes, core::MetricsAccumulator(sim.plant().states(), ts));
        run.lanes.assign(run.keepTrace ? lanes : 0, {});
        for (auto& l : run.lanes) l.reserve(static_cast<std::size_t>(last) + 1);
        // The same rows as Simulator::run (t = 0, Ts, …, duration), stepped here so that a cancel
        // is seen during a long run.
        std::vector<core::Sample> rows(lanes);
        for (std::uint64_t k = 0; k <= last; ++k) {
            if (k % kCancelCheckEvery == 0 && cancelled(cancel)) return;
            if (!sim.step(rows)) break;
            for (std::size_t i = 0; i < lanes; ++i) {
                if (run.keepTrace) run.lanes[i].push_back(rows[i]);
                acc[i].add(rows[i]);
            }
        }
        run.metrics.clear();
        for (const auto& a : acc) run.metrics.push_back(a.result());
        if (sim.status() != core::RunStatus::Running) run.stopped = sim.message();
        run.finished = true;
    } catch (const std::exception& e) {
        run.stopped = e.what();
        run.finished = true;
    }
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
