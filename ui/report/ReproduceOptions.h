// SPDX-License-Identifier: MIT
#pragma once
// What a reproduction is asked to do (ReproductionRunner::start). checkOptions() states the
// limits and names the option that breaks one.
#include "FigureRenderer.h"
#include "ReproductionPlan.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace hsmc::report {

/// The paper's durations scaled by `hsmc-cli reproduce --short` and the lab's "quick look".
inline constexpr double kShortDurationScale = 0.2;

struct ReproduceOptions {
    QString outDir;              ///< created if missing
    double durationScale = 1.0;  ///< each case runs for its paper duration × this (0 < x ≤ 100)
    FigureSize figureSize;       ///< PNG size in pixels and the DPI that sizes fonts and lines
    bool svg = true;             ///< also write each figure as SVG
    int threads = 0;             ///< simulation threads; 0: one per core (the results do not depend on it)
    QString command;             ///< how to rerun, quoted in the report; empty: built from the options
    std::vector<ReproductionSetting> settings = ReproductionPlan::standardSettings();
    /// The disturbance seeds every claim is judged on, for each setting without a seed of its
    /// own (metrics-only runs beside the runs that draw the figures); empty: the presets' seed.
    std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5};
    /// Also run the grid mismatch term × S_scale (ClaimJudgement.h) on those seeds, to say which
    /// settings make a failing claim hold.
    bool grid = true;
};

/// What a reproduction runs: the options' settings first (in their order), then a metrics-only
/// copy of each per judging seed, then the grid's points per seed.
struct ExpandedPlan {
    std::vector<ReproductionSetting> settings;
    std::vector<std::vector<std::size_t>> judged;  ///< [options' setting]: the settings its claims are judged on
    std::vector<std::vector<std::size_t>> grid;    ///< [claimGrid() point]: its settings, one per seed; or empty
};
[[nodiscard]] ExpandedPlan expandPlan(const ReproduceOptions& o);

/// Why these options cannot run (naming the option), or nullopt.
[[nodiscard]] std::optional<QString> checkOptions(const ReproduceOptions& o);

/// The files a successful reproduction writes (relative to outDir), in writing order: the
/// traces, the figures (PNG, then SVG if asked) of each setting with outputs, report.md, report.html.
[[nodiscard]] QStringList expectedFiles(const ReproduceOptions& o);

}  // namespace hsmc::report
