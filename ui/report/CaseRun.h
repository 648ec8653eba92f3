// SPDX-License-Identifier: MIT
#pragma once
// The simulations of a reproduction: each case is one side-by-side run of a scenario whose every
// sample is kept (the figures and the traces need the whole trace) and measured per lane.
// Qt-free, so it can move into core's batch room once that room runs traced cases too
// (core::runBatch returns metrics only).
//
// Threads: runCases() may be called from any thread and blocks until every case has finished or
// the cancel token is set; it spreads the cases over `threads` std::threads (the caller's thread
// works too). Each case owns its Simulator and writes only its own CaseRun, so the results are
// the same whatever the thread count. `progress` is called on a worker thread, one call at a
// time, after each finished case.
#include "metrics/Metrics.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace hsmc::report {

/// One run: the scenario in, every lane's trace and metrics out.
struct CaseRun {
    core::Scenario scenario;                       ///< in: run for scenario.duration
    bool keepTrace = true;                         ///< in: keep every sample; false: metrics only (lanes stay empty)
    std::vector<std::vector<core::Sample>> lanes;  ///< out: per lane, rows t = 0, Ts, … (fewer if it stopped)
    std::vector<core::Metrics> metrics;            ///< out: per lane
    std::string stopped;    ///< out: why the run stopped before its end (diverged, singular, refused), or empty
    bool finished = false;  ///< out: false when cancelled before or during the run
};

struct CaseRunOptions {
    int threads = 0;  ///< worker threads; 0: one per core
    /// After each finished case: (cases finished so far, total, index of the case just finished).
    std::function<void(std::size_t done, std::size_t total, std::size_t index)> progress;
    const std::atomic<bool>* cancel = nullptr;  ///< when it becomes true, runs stop within a few hundred steps
};

/// Runs every case; returns false when cancelled (the unfinished cases have finished == false).
bool runCases(std::span<CaseRun> cases, const CaseRunOptions& options = {});

/// Runs one case on the calling thread (the same code runCases uses).
void runCase(CaseRun& run, const std::atomic<bool>* cancel = nullptr);

}  // namespace hsmc::report
