// SPDX-License-Identifier: MIT
#pragma once
// Running a study's cells (StudySpec.h) through the batch runner (batch/Batch.h) and measuring each
// lane of each cell. Used by `hsmc-cli study`, the lab's Robustness window and the tuner.
//
// Each lane of a cell runs on its own (the cell's scenario with that lane alone): the simulator
// stops every lane when one falls, and a study compares the lanes pairwise, so one controller's
// fall must not end the other's run. Alone, a lane meets the same disturbance and noise as side
// by side (both are drawn once per sample for every lane), so its trace is its side-by-side one.
//
// Thread use: runCells blocks its caller; it spreads the cells over `threads` workers (the caller
// works too). progress is called one call at a time (on the caller's thread, as each batch of
// cells completes); cancel may be set from any thread. Results depend only on the spec and the
// cell indices (any thread count, any order).
#include "study/StudySpec.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace hsmc::core {

/// What one lane of one cell measured (the study's metrics).
struct LaneOutcome {
    RunStatus status = RunStatus::Running;  ///< Running = reached the duration
    bool success = false;                   ///< SuccessCriteria
    double tEnd = 0.0;                      ///< s, where the run stopped
    double settlingTime = 0.0;              ///< Metrics::settlingTimeAll, s; NaN when it never settled
    double iae = 0.0;                       ///< Σ_i ∫|x_{2i−1}| dt over the positions (state units · s)
    double peakAbsU = 0.0;                  ///< max |u|
    double rmsULastSecond = 0.0;            ///< NaN unless the run reached its duration
    double chatteringIndex = 0.0;           ///< Σ|Δu| / duration, per s
};

struct CellResult {
    std::size_t index = 0;
    std::vector<double> values;      ///< cellValues(spec, index)
    std::vector<LaneOutcome> lanes;  ///< one per lane of the base, in lane order
    std::string message;             ///< why a lane stopped or the cell was refused; empty otherwise
};

/// The metrics a study reports and a map may be coloured by, in column order.
enum class StudyMetric { Success, SettlingTime, Iae, PeakAbsU, RmsULastSecond, ChatteringIndex };
inline constexpr StudyMetric kStudyMetrics[] = {
    StudyMetric::Success,  StudyMetric::SettlingTime,   StudyMetric::Iae,
    StudyMetric::PeakAbsU, StudyMetric::RmsULastSecond, StudyMetric::ChatteringIndex};
/// "success", "settling_time", "iae", "peak_u", "rms_u_last_s", "chattering"
[[nodiscard]] std::string_view metricId(StudyMetric m);
[[nodiscard]] std::string_view metricLabel(StudyMetric m);  ///< "settling time", …
[[nodiscard]] std::string_view metricUnit(StudyMetric m);   ///< "s", …
[[nodiscard]] std::optional<StudyMetric> metricFromId(std::string_view id);
/// The value of m for one lane (Success: 1 or 0).
[[nodiscard]] double metricValue(const LaneOutcome& o, StudyMetric m);

struct StudyRunOptions {
    int threads = 0;  ///< 0 = one per core
    /// After each finished cell, with that cell's result (in completion order, not index order).
    std::function<void(std::size_t done, std::size_t total, const CellResult& cell)> progress;
    const std::atomic<bool>* cancel = nullptr;  ///< cells not run come back absent (see runCells)
};

/// Runs the given cells (indices into the study, any order). Returns one result per cell that
/// finished, in the order of `cells`; when cancelled, the cells not finished are left out (a
/// cell is never half-reported).
[[nodiscard]] std::vector<CellResult> runCells(const StudySpec& s, std::span<const std::size_t> cells,
                                               const StudyRunOptions& options = {});
/// One cell, on the calling thread.
[[nodiscard]] CellResult runCell(const StudySpec& s, std::size_t index, const std::atomic<bool>* cancel = nullptr);

}  // namespace hsmc::core
