// SPDX-License-Identifier: MIT
#include "batch/BatchPath.h"

#include "batch/PackRunner.h"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>

namespace hsmc::core {

bool cpuHasAvx2()
{
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

BatchPath resolve(BatchPath path)
{
    if (path == BatchPath::Auto) {
        path = BatchPath::Avx2;
        if (const char* env = std::getenv("HSMC_BATCH_PATH")) {
            const std::string_view v(env);
            if (v == "scalar") path = BatchPath::Scalar;
            if (v == "sse2") path = BatchPath::Sse2;
        }
    }
    if (path == BatchPath::Avx2 && !cpuHasAvx2()) path = BatchPath::Sse2;
    return path;
}

std::vector<RunResult> runBatchOn(std::span<const Scenario> scenarios, const BatchOptions& options, BatchPath path,
                                  const BatchObserver& observer)
{
    path = resolve(path);
    const std::size_t total = scenarios.size();
    std::vector<RunResult> results(total);
    // Workers pull item indices from an atomic counter; each writes only its own slots, and
    // join() publishes them all to the caller. (Plain std::thread: ThreadSanitizer sees its
    // synchronisation, so the threads test stays meaningful.)
    std::atomic<std::size_t> next{0};
    std::mutex progressMutex;
    std::size_t done = 0;
    auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
    auto report = [&] {
        if (!options.progress) return;
        std::lock_guard lock(progressMutex);
        options.progress(++done, total);
    };
    // Item i the scalar way: runAndMeasure, or cancelled before it starts.
    auto scalarItem = [&](std::size_t i) {
        if (cancelled()) {
            results[i].status = RunStatus::Cancelled;
            results[i].message = "cancelled before it started";
        } else {
            RunOptions runOptions;
            runOptions.lanes = options.lanes;
            runOptions.cancel = options.cancel;
            if (observer)
                runOptions.sink = [&observer, i](std::uint64_t k, std::span<const Sample> rows) {
                    observer(i, k, rows);
                };
            results[i] = runAndMeasure(scenarios[i], runOptions);
        }
        report();
    };
    auto scalarWorker = [&] {
        for (std::size_t i = next++; i < total; i = next++) scalarItem(i);
    };
    // The kernel's worker: its pack takes items while it has slots for them; an item the kernel
    // cannot do exactly runs the scalar way in between.
    const detail::PackRunner::StepFn stepFn =
        path == BatchPath::Avx2 ? detail::stepPendubotPackAvx2 : detail::stepPendubotPackSse2;
    auto packWorker = [&] {
        detail::PackRunner runner(stepFn, options.lanes, options.cancel, observer ? &observer : nullptr);
        std::optional<std::size_t> pending;
        bool exhausted = false;
        std::vector<std::pair<std::size_t, RunResult>> finished;
        for (;;) {
            while (!exhausted || pending) {
                if (!pending) {
                    const std::size_t i = next++;
                    if (i >= total) {
                        exhausted = true;
                        break;
                    }
                    if (cancelled() || !detail::packable(scenarios[i], options.lanes)) {
                        scalarItem(i);
                        continue;
                    }
                    pending = i;
                }
                if (runner.lanesOf(scenarios[*pending]) > runner.freeSlots()) break;
                // Pulled before the cancel perhaps: look again now that it starts.
                if (cancelled() || !runner.start(*pending, scenarios[*pending])) scalarItem(*pending);
                pending.reset();
            }
            if (runner.empty()) {
                if (exhausted && !pending) return;
                continue;
            }
            runner.step(finished);
            for (auto& [i, r] : finished) {
                results[i] = std::move(r);
                report();
            }
            finished.clear();
        }
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned wanted = options.threads > 0 ? static_cast<unsigned>(options.threads) : cores;
    const auto count = static_cast<unsigned>(std::min<std::size_t>(wanted, total));
    auto worker = [&] { path == BatchPath::Scalar ? scalarWorker() : packWorker(); };
    std::vector<std::thread> pool;
    pool.reserve(count);
    for (unsigned t = 1; t < count; ++t) pool.emplace_back(worker);
    if (count > 0) worker();  // the calling thread works too
    for (auto& t : pool) t.join();
    return results;
}

}  // namespace hsmc::core
