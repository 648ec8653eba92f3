// SPDX-License-Identifier: MIT
#pragma once
// The tuner's cost: a weighted sum of run metrics, aggregated over the draws (mean, worst or a
// quantile), with a large penalty for a run that falls, diverges, turns singular or is refused.
#include "batch/RunAndMeasure.h"
#include "study/StudyRunner.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

enum class TuneMetric {
    SettlingTime,  ///< settling_time: Metrics::settlingTimeAll, s (never settled: the run's duration)
    Iae,           ///< iae: Σ over the positions of ∫|x_{2i−1}| dt (as a study reports it)
    IaeX1,         ///< iae_x1: ∫|x_1| dt alone
    PeakAbsU,      ///< peak_u: max |u|
    IntegralU2,    ///< u2: ∫u² dt (control energy)
    Chattering,    ///< chattering: Σ|Δu| / duration
};
[[nodiscard]] std::string_view metricId(TuneMetric m);
[[nodiscard]] std::optional<TuneMetric> tuneMetricFromId(std::string_view id);
/// "settling_time, iae, iae_x1, peak_u, u2, chattering"
[[nodiscard]] std::string tuneMetricIds();

struct CostTerm {
    TuneMetric metric = TuneMetric::Iae;
    double weight = 1.0;
};

enum class AggregateKind { Mean, Worst, Quantile };
struct Aggregate {
    AggregateKind kind = AggregateKind::Mean;
    double q = 0.9;  ///< Quantile
};
/// "mean", "worst" or "qNN" (0 < NN < 100); nullopt otherwise.
[[nodiscard]] std::optional<Aggregate> aggregateFromString(std::string_view s);
[[nodiscard]] std::string toString(const Aggregate& a);
[[nodiscard]] double aggregate(std::span<const double> values, const Aggregate& a);

struct CostSpec {
    std::vector<CostTerm> terms;  ///< single-objective: their weighted sum; nsga2: one objective each
    Aggregate over;
    /// Cost of a run that did not reach its duration: penalty · (2 − tEnd/duration), so a later
    /// fall is less bad and the optimiser still sees a slope among failures.
    double penalty = 1e4;
};

/// The value of m for one finished run (lane 0 of r).
[[nodiscard]] double metricValue(const RunResult& r, TuneMetric m, double duration);
/// Whether r counts as a failure for the cost (it stopped before its duration, or never ran).
[[nodiscard]] bool failed(const RunResult& r);

/// One candidate's cost over its draws.
struct CandidateCost {
    double cost = 0.0;               ///< the aggregate of the per-draw weighted sums
    std::vector<double> objectives;  ///< per term: the aggregate of weight · metric (penalty when failed)
    std::vector<double> metrics;     ///< per term: the aggregate of the raw metric over the finished draws
    std::size_t failures = 0;        ///< draws that fell, diverged, turned singular or were refused
    /// Lanes tuned together (shared surfaces): each lane's own cost, in lane order; empty for one lane.
    std::vector<CandidateCost> lanes;
};
/// Lanes tuned together: cost, objectives and metrics are the mean of the lanes' (each lane's
/// aggregated over the draws first, so a fall in either lane brings its penalty), failures the sum
/// over the lanes; lanes keeps each. One lane: that lane's cost as it is.
[[nodiscard]] CandidateCost combineLanes(std::vector<CandidateCost> lanes);
/// The cost of one candidate from its runs, one per draw.
[[nodiscard]] CandidateCost candidateCost(std::span<const RunResult> runs, const CostSpec& spec, double duration);
/// The study's metric of a cost term; nullopt for the terms a study does not report (iae_x1, u2).
[[nodiscard]] std::optional<StudyMetric> studyMetric(TuneMetric m);
/// The same cost from a study's outcomes of one lane, one per draw (core/study, as hsmc-cli study
/// measures them); nullopt when a term is not a study metric.
[[nodiscard]] std::optional<CandidateCost> candidateCost(std::span<const LaneOutcome> lanes, const CostSpec& spec,
                                                         double duration);

}  // namespace hsmc::core
