// SPDX-License-Identifier: MIT
#pragma once
// A robustness study: one scenario (the base) varied over a grid of one or two axes, or over N
// random draws from stated distributions. Each variant is a cell; a cell runs every lane of the
// base side by side on the same draw (the same x0, true plant and disturbance sequence), so the
// controllers are compared pairwise. Files: ui/io/StudyFile.h (JSON); running: StudyRunner.h;
// statistics: StudyStats.h.
//
// What a study may vary (StudySpec::axes / random; studyVariables lists them with units):
//   - a controller parameter, core::parameterNames(): c1.., lambda1.., k, eta, dbar1.., k1,
//     s_scale, p1..p7, y1..y7 — set in every lane (a lane whose controller does not read it,
//     controllerReads, is unaffected by it);
//   - a numeric simulation or true-plant name of sim/EventLog.h: amplitude, seed, err.<parameter>,
//     fric.v<i>, fric.c<i>, u_max, lag, sigma<j>, actuation_delay, measurement_delay, …;
//   - "x0.<j>", j = 1..2n: a component of the initial state (state units).
//
// Deterministic: a cell's values and scenario depend only on the spec and the cell's index, never
// on which other cells run, in which order or on which thread.
#include "sim/Scenario.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

enum class StudyForm {
    Grid,        ///< every point of a 1-D or 2-D grid over `axes`
    MonteCarlo,  ///< `runs` random draws of `random`
};

enum class Spacing { Linear, Log };

/// One grid axis: `points` values from lo to hi inclusive (points ≥ 2; Log: lo, hi > 0).
struct GridAxis {
    std::string name;  ///< a study variable (see the header)
    double lo = 0.0;
    double hi = 1.0;
    int points = 16;
    Spacing spacing = Spacing::Linear;
};

enum class DistributionKind {
    Uniform,  ///< U[a, b]
    Normal,   ///< N(mean a, standard deviation b), b ≥ 0
};

/// One randomly drawn study variable of a Monte-Carlo study.
struct RandomVariable {
    std::string name;
    DistributionKind kind = DistributionKind::Uniform;
    double a = 0.0;
    double b = 0.0;
};

/// When a lane's run counts as a success: it reached the scenario's duration (no divergence, fall
/// or singular law) and every position settled (Metrics::settlingTimeAll) within settleWithin s.
struct SuccessCriteria {
    double settleWithin = 5.0;
};

struct StudySpec {
    std::string name;
    std::string description;
    Scenario base;  ///< what every cell starts from
    StudyForm form = StudyForm::Grid;
    std::vector<GridAxis> axes;          ///< Grid: one or two (cell index = iy·nx + ix)
    std::vector<RandomVariable> random;  ///< MonteCarlo: may be empty (then only the seed varies)
    std::size_t runs = 0;                ///< MonteCarlo: N ≥ 1
    /// The study's seed: the Monte-Carlo draws, and the disturbance seeds when perCellSeed.
    std::uint64_t seed = 1;
    /// true: cell i's disturbance seed is cellSeed(spec, i), its own; false: every cell keeps the
    /// base scenario's sim.seed (a grid then compares points on one disturbance sequence). A study
    /// variable named "seed" overrides both.
    bool perCellSeed = true;
    SuccessCriteria success;
};

/// The first thing wrong with s, naming the field, in words a user can act on; nullopt when usable.
/// Checks the base scenario, the form's fields, every variable name and range, and that the cells
/// at the corners of the grid (or the distributions' supports) give valid scenarios where that
/// can be known without running (e.g. c1 above its bound c_10 is allowed: that cell fails).
[[nodiscard]] std::optional<std::string> validate(const StudySpec& s);

/// Number of cells: the product of the axes' points, or runs. Study sizes are capped at
/// kMaxStudyCells (validate refuses more).
[[nodiscard]] std::size_t cellCount(const StudySpec& s);
inline constexpr std::size_t kMaxStudyCells = 1u << 20;

/// The names of the study's variables in column order (axes, or random variables).
[[nodiscard]] std::vector<std::string> variableNames(const StudySpec& s);
/// Cell i's value of each variable, in variableNames order. Grid: the axis points; Monte-Carlo:
/// draws from a counter-based generator keyed by (seed, i, variable), so cell i's draw does not
/// depend on any other cell.
[[nodiscard]] std::vector<double> cellValues(const StudySpec& s, std::size_t i);
/// Cell i's disturbance seed when perCellSeed (a mix of the study seed and i; never 0).
[[nodiscard]] std::uint64_t cellSeed(const StudySpec& s, std::size_t i);

/// Cell i's scenario: the base with cellValues applied to every lane (and the seed rule). A value
/// the scenario refuses (say k < 0, or a fuzzy peak past its neighbour) gives `refused` with the
/// reason; that cell is reported as Refused, not run.
struct CellScenario {
    Scenario scenario;
    std::optional<std::string> refused;
};
[[nodiscard]] CellScenario cellScenario(const StudySpec& s, std::size_t i);

/// Every cell index once, coarse to fine: for a grid, the cells on the subgrid of stride 2^m come
/// before those of stride 2^(m−1), … 1 (so the first quarter of a 64×64 grid is an even 32×32
/// picture, the first 1/16 an even 16×16); for Monte-Carlo, 0, 1, … N − 1. Empty for a study
/// with more than kMaxStudyCells cells (validate refuses it).
[[nodiscard]] std::vector<std::size_t> coarseToFine(const StudySpec& s);

/// A study variable in words, for an axis picker and an axis title.
struct StudyVariableInfo {
    std::string name;    ///< "c1", "err.m1", "x0.1", "amplitude", …
    std::string label;   ///< "c₁ (slope of s₁)", "error of m1", "x₁(0)", …
    std::string unit;    ///< "1/s", "rad", "", …
    double paper = 0.0;  ///< its value in the paper's case (Scenario::paper) — the nominal point
    double lo = 0.0;     ///< a sensible default range around it (c_i: 0.7 … 1.3 × paper, capped at c_i0)
    double hi = 1.0;
};
/// Every variable a study of this plant may vary. Throws std::invalid_argument for an unknown plant.
[[nodiscard]] std::vector<StudyVariableInfo> studyVariables(std::string_view plantId);
/// The entry of name, or nullopt when it is not a study variable of the plant.
[[nodiscard]] std::optional<StudyVariableInfo> studyVariable(std::string_view plantId, std::string_view name);

/// A line a map draws across one axis: the bound c_i0 of a slope axis c_i ("c₁₀ = 66.97" on the
/// Pendubot), the singular weight of a lambda_1 axis (≈ 1.896 on the Pendubot with the base's
/// other gains).
struct StudyGuide {
    std::size_t axis = 0;  ///< which axis (0 = x, 1 = y) the line is a value of
    double value = 0.0;
    std::string label;
};
[[nodiscard]] std::vector<StudyGuide> studyGuides(const StudySpec& s);

/// The value of lambda_1 at which |Σ alpha_i b_i(0)| = 0 for p on plant (the law is singular
/// there); NaN when there is none (n < 2 or b_2(0) = 0). Moved here from the lab's stop causes.
[[nodiscard]] double singularLambda1(const Plant& plant, const ControllerParams& p);

}  // namespace hsmc::core
