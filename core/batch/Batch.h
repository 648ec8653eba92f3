// SPDX-License-Identifier: MIT
#pragma once
// Many runs at once: a list of scenarios, each run and measured on its own (runAndMeasure), spread
// over std::thread workers. The Monte-Carlo studies, robustness sweeps, tuning and cluster shards
// all come through here.
//
// Deterministic: every item depends only on its own scenario (its seed is the scenario's own
// sim.seed), and results come back in input order, so the same list gives the same results for
// any thread count.
//
// The items the SIMD kernel can do exactly (the Pendubot with an ideal plant, RK4 and HRSMC/HRFSMC
// lanes: batch/BatchPath.h) run several at once on each worker, their lanes integrated side by
// side; their results are bit for bit runAndMeasure's, whatever the vector width, the other runs
// beside them or the thread count. Every other item runs through runAndMeasure.
//
// Thread use: runBatch blocks its caller until every item is done or cancelled; the caller's
// thread works too. The items share nothing but the const input. progress is called from the
// worker threads, one call at a time (under a lock), with done rising 1, 2, …, total; cancel is
// read by every worker before it starts an item and every 1024 samples within one (a worker's
// kernel runs started before the cancel stop at their next such poll), and may be set from any
// thread.
#include "batch/RunAndMeasure.h"
#include "sim/Scenario.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace hsmc::core {

struct BatchOptions {
    int threads = 0;  ///< workers; 0 = one per core (std::thread::hardware_concurrency)
    /// After each finished item (see the header for the threads it is called from). May be empty.
    std::function<void(std::size_t done, std::size_t total)> progress;
    /// Set to true to stop: items not yet run come back with status Cancelled. May be null.
    const std::atomic<bool>* cancel = nullptr;
    std::uint32_t lanes = kAllLanes;  ///< which lanes of every scenario run (RunOptions::lanes)
};

/// One result per scenario, in input order whatever the thread count.
[[nodiscard]] std::vector<RunResult> runBatch(std::span<const Scenario> scenarios, const BatchOptions& options = {});

/// `runs` copies of s with seeds firstSeed, firstSeed + 1, … (a Monte-Carlo study's items).
[[nodiscard]] std::vector<Scenario> seedSweep(const Scenario& s, std::size_t runs, std::uint64_t firstSeed = 1);

}  // namespace hsmc::core
