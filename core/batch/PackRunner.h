// SPDX-License-Identifier: MIT
#pragma once
// One batch worker's runs on the SIMD kernel: up to kPackSlots lanes of several scenarios at once,
// each run at its own sample, a finished run's slots taken by the next item. Everything but the
// integration is done lane by lane with the scalar code itself (the limits check, the disturbance,
// the controllers' law, MetricsAccumulator), in the order sim/Simulator.h gives, so a run's
// RunResult is the one runAndMeasure gives for it, bit for bit. Private to core/batch.
//
// Thread use: one per worker thread; nothing shared.
#include "batch/BatchPath.h"
#include "batch/PendubotPack.h"
#include "batch/RunAndMeasure.h"
#include "sim/Scenario.h"

#include <atomic>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace hsmc::core::detail {

/// Whether the kernel does s exactly (with these lanes selected): the Pendubot, an ideal true
/// plant, RK4, HRSMC/HRFSMC lanes, a scenario that validates. Anything else goes the scalar way.
[[nodiscard]] bool packable(const Scenario& s, std::uint32_t lanes);

class PackRunner {
public:
    using StepFn = void (*)(PendubotPack&);
    /// cancel may be null; observer may be null (the test-only per-sample view).
    PackRunner(StepFn stepFn, std::uint32_t lanes, const std::atomic<bool>* cancel, const BatchObserver* observer);
    ~PackRunner();
    PackRunner(const PackRunner&) = delete;
    PackRunner& operator=(const PackRunner&) = delete;

    [[nodiscard]] int freeSlots() const;
    /// Lanes item s would take (its selected lanes).
    [[nodiscard]] int lanesOf(const Scenario& s) const;
    /// Starts s as item `item` (s must be packable and fit freeSlots()). False when it cannot be
    /// set up (the caller then runs it the scalar way).
    bool start(std::size_t item, const Scenario& s);
    [[nodiscard]] bool empty() const { return runs_.empty(); }
    /// One sample of every run; the runs that ended are appended to done and leave the pack.
    void step(std::vector<std::pair<std::size_t, RunResult>>& done);

private:
    struct Run;
    /// The scalar part of one sample of run r before the integration; false when it ended.
    bool prepare(Run& r);
    void finish(Run& r, std::vector<std::pair<std::size_t, RunResult>>& done);

    StepFn step_;
    std::uint32_t lanes_;
    const std::atomic<bool>* cancel_;
    const BatchObserver* observer_;
    PendubotPack pack_{};
    std::vector<std::unique_ptr<Run>> runs_;
};

}  // namespace hsmc::core::detail
