// SPDX-License-Identifier: MIT
#pragma once
// Performance measures of one controller's trace, computed incrementally so the same code serves
// a finished CLI run and the GUI's live table. Memory is bounded: only the last second of u is
// kept (a ring of ceil(1 s / Ts) values).
#include "sim/Sample.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace hsmc::core {

struct Metrics {
    int states = 0;
    double duration = 0.0;  ///< t_last − t_first, s
    /// Per state: the last time |x_j| was outside 2 % of its peak |x_j|, from the first row (0 for
    /// a state that is identically 0). NaN when it never settled: still outside its band at the
    /// last row, or the run stopped early (MetricsAccumulator::markStopped).
    std::array<double, kMaxStates> settlingTime{};
    /// Per state: the largest excursion on the side opposite to x_j(0) (≥ 0; state units).
    std::array<double, kMaxStates> overshoot{};
    std::array<double, kMaxStates> iae{};  ///< ∫|x_j| dt
    double peakAbsU = 0.0;                 ///< max |u|
    double integralU2 = 0.0;               ///< ∫u² dt
    double chatteringIndex = 0.0;          ///< Σ|u_{k+1} − u_k| / duration (total variation per second)
    double rmsULastSecond = 0.0;           ///< RMS of u over the last second
    int signChangesLastSecond = 0;         ///< sign changes of u over the last second
    /// The largest of the position settling times (x1, x3, …): when the whole plant has settled;
    /// NaN when one of them never settled.
    [[nodiscard]] double settlingTimeAll() const;
};

class MetricsAccumulator {
public:
    /// states = 2n; ts = sample period (s), which sets the last-second window.
    MetricsAccumulator(int states, double ts);
    void add(const Sample& s);
    /// The run stopped before its end (diverged, fell, …): nothing it measured has settled.
    void markStopped() { stopped_ = true; }
    void reset();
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
    std::vector<double> window_;  // ring of the last second of u
    std::size_t head_ = 0, filled_ = 0;
};

}  // namespace hsmc::core
