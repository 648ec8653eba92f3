// SPDX-License-Identifier: MIT
#pragma once
// Performance measures of one controller's trace (MetricsAccumulator computes them).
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
    /// Per state: the RMS of x_j over the last second (state units), and how often x_j changed
    /// sign there — what "the angle's oscillation" is measured by (the same window as u's).
    std::array<double, kMaxStates> rmsXLastSecond{};
    std::array<int, kMaxStates> signChangesXLastSecond{};
    /// The largest of the position settling times (x1, x3, …): when the whole plant has settled;
    /// NaN when one of them never settled.
    [[nodiscard]] double settlingTimeAll() const;
};

}  // namespace hsmc::core
