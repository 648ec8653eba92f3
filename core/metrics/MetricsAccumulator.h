// SPDX-License-Identifier: MIT
#pragma once
// Performance measures of one controller's trace, computed incrementally so the same code serves
// a finished CLI run and the GUI's live table. Memory is bounded: only the last second of u is
// kept (a ring of ceil(1 s / Ts) values), and of x.
#include "metrics/Metrics.h"
#include "sim/Sample.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hsmc::core {

class MetricsAccumulator {
public:
    /// states = 2n; ts = sample period (s), which sets the last-second window.
    MetricsAccumulator(int states, double ts);
    void add(const Sample& s);
    /// The run stopped before its end (diverged, fell, …): nothing it measured has settled.
    void markStopped() { stopped_ = true; }
    void reset();
    /// A new span starts with the next sample (the lab's live table: "since the last edit"):
    /// from it on, every measure is of the span alone — the settling time counts from its first
    /// sample, IAE, peak |u|, ∫u², the chattering index and the last-second window cover the span
    /// only — except the 2 % settling bands, which keep the peaks |x_j| seen since construction
    /// or reset() (so a state that has settled stays settled after an edit that does not disturb
    /// it, and a disturbed one is measured against the same band). A whole run never calls it.
    void restartSpan();
    [[nodiscard]] Metrics result() const;
    [[nodiscard]] std::uint64_t count() const { return count_; }

private:
    int states_;
    double ts_;
    std::uint64_t count_ = 0;
    bool stopped_ = false;
    double tFirst_ = 0.0, tLast_ = 0.0;
    State x0_{};
    State peak_{};
    State lastOutside_{};
    State overshoot_{};
    State iae_{};
    State lastX_{};  // the previous row's x: it holds over [t_last, t) like u
    double peakU_ = 0.0, integralU2_ = 0.0, variation_ = 0.0, lastU_ = 0.0;
    std::vector<double> window_;   // ring of the last second of u
    std::vector<double> windowX_;  // the same ring for x: states_ values per slot
    std::size_t head_ = 0, filled_ = 0;
};

}  // namespace hsmc::core
