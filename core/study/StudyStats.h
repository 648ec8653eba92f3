// SPDX-License-Identifier: MIT
#pragma once
// The statistics a study reports: Wilson score intervals for success rates, McNemar's exact test
// for paired successes, the Wilcoxon signed-rank test for a paired metric, and sample quantiles —
// and the summary of a whole study built from them. Written here because no library the lab
// already uses offers them (Boost.Math has the distributions these use; Boost.Math's
// quantile/cdf functions are what the p-values are computed from).
#include "study/StudyRunner.h"

#include <cstddef>
#include <span>
#include <vector>

namespace hsmc::core {

struct Interval {
    double lo = 0.0;
    double hi = 0.0;
};
/// Wilson score interval of successes/n at confidence `level` (default 95 %); {0, 1} when n = 0.
[[nodiscard]] Interval wilsonInterval(std::size_t successes, std::size_t n, double level = 0.95);

/// McNemar's test on paired outcomes: b = pairs where only A succeeded, c = only B. Exact two-sided
/// binomial p-value (1 when b + c = 0).
struct McNemarTest {
    std::size_t onlyA = 0;
    std::size_t onlyB = 0;
    double pValue = 1.0;
};
[[nodiscard]] McNemarTest mcnemar(std::span<const bool> a, std::span<const bool> b);

/// Wilcoxon signed-rank test on paired differences d (NaNs dropped, zeros dropped as in Wilcoxon's
/// original): n = pairs used, W+ = sum of the ranks of positive d (average ranks for ties),
/// two-sided p-value — exact for n ≤ 25 without ties, normal approximation with tie and
/// continuity corrections otherwise. pValue = 1 when n = 0.
struct WilcoxonTest {
    std::size_t n = 0;
    double wPlus = 0.0;
    double pValue = 1.0;
};
[[nodiscard]] WilcoxonTest wilcoxonSignedRank(std::span<const double> differences);

/// Sample quantile q ∈ [0, 1] of the finite values (linear interpolation between order statistics,
/// "type 7"); NaN when there are none.
[[nodiscard]] double quantile(std::span<const double> values, double q);

/// One metric over a study, per lane, and paired across the first two lanes.
struct MetricSummary {
    StudyMetric metric{};
    struct PerLane {
        std::size_t n = 0;  ///< finite values
        double q05 = 0, q25 = 0, median = 0, q75 = 0, q95 = 0;
    };
    std::vector<PerLane> lanes;
    /// Lane 1 − lane 0 on the cells where both are finite (HRFSMC − HRSMC by default).
    PerLane difference;
    WilcoxonTest test;
};

struct StudySummary {
    std::size_t cells = 0;  ///< results summarised
    struct LaneRate {
        std::size_t successes = 0;
        std::size_t n = 0;
        Interval wilson95;
    };
    std::vector<LaneRate> success;       ///< per lane
    McNemarTest successTest;             ///< lane 0 vs lane 1
    std::vector<MetricSummary> metrics;  ///< every StudyMetric but Success, in kStudyMetrics order
};
/// The summary of results (any order; lanes = the first result's lane count).
[[nodiscard]] StudySummary summarise(std::span<const CellResult> results);

}  // namespace hsmc::core
