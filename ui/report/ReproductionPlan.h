// SPDX-License-Identifier: MIT
#pragma once
// What a reproduction runs: the paper's cases (both plants × k1 = 0.01 and k1 = 5, Help ▸ Method,
// "The plants") under each of a list of settings, each case built from one of the built-in
// presets (<plant>-<preset infix>-k1-<k1>.json), and where each output file goes.
//
// The standard plan has two settings: "default" (mismatch term sgn, S_scale = 1) and
// "paper-like" (mismatch term none, S_scale = 0.001). A setting may override the disturbance
// seed, the mismatch term and S_scale, and may ask for metrics only (no traces, no figures), so
// a seed sweep or a grid of settings is a longer list of settings, not new code.
#include "control/ControllerParams.h"
#include "sim/Scenario.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace hsmc::report {

struct ReproductionSetting {
    QString id;           ///< "default", "paper-like": the name in the report, and the folder of its files
    QString title;        ///< for people, e.g. "default settings (mismatch term sgn, S_scale = 1)"
    QString presetInfix;  ///< which built-in presets: "paper" or "paper-like"
    std::optional<std::uint64_t> seed;           ///< overrides the presets' disturbance seed
    std::optional<core::MismatchTerm> mismatch;  ///< overrides every lane's mismatch term
    std::optional<double> sScale;                ///< overrides every lane's S_scale (> 0)
    bool outputs = true;                         ///< write its traces and figures; false: metrics and verdicts only
};

/// A plant the paper treats, with what its figures need.
struct ReproductionPlant {
    const char* id;            ///< core plant id
    const char* inputCaption;  ///< what u is, for a caption: "torque on link 1"
    double zoomFrom, zoomTo;   ///< s, the paper's zoom window
};

/// One case: indices into the plan's settings, plants() and k1Values().
struct ReproductionCase {
    std::size_t setting = 0, plant = 0, k1 = 0;
};

class ReproductionPlan {
public:
    /// The plan of these settings (default: standardSettings()).
    explicit ReproductionPlan(std::vector<ReproductionSetting> settings = standardSettings());

    /// "default" and "paper-like", both with outputs.
    [[nodiscard]] static std::vector<ReproductionSetting> standardSettings();
    /// The Pendubot and the cart double pendulum, in that order.
    [[nodiscard]] static std::span<const ReproductionPlant> plants();
    /// HRFSMC's k1 in the paper's two cases: 0.01 (Figures 7–10, 15–19) and 5 (11–13, 20–23).
    [[nodiscard]] static std::span<const double> k1Values();
    /// "0.01" or "5", as in the preset names.
    [[nodiscard]] static QString k1Text(std::size_t k1);
    /// The plant's name for people, from core ("Pendubot").
    [[nodiscard]] static QString plantTitle(std::size_t plant);

    [[nodiscard]] const std::vector<ReproductionSetting>& settings() const { return settings_; }
    /// Every case, setting-major then plant then k1 (the order of the runs and of the traces).
    [[nodiscard]] std::size_t caseCount() const;
    [[nodiscard]] ReproductionCase caseAt(std::size_t index) const;
    [[nodiscard]] std::size_t caseIndex(std::size_t setting, std::size_t plant, std::size_t k1) const;

    /// ":/presets/pendubot-paper-k1-0.01.json"
    [[nodiscard]] QString presetPath(const ReproductionCase& c) const;
    /// "Pendubot, default, k1 = 0.01"
    [[nodiscard]] QString caseTitle(const ReproductionCase& c) const;
    /// The case's trace relative to the output folder: "default/pendubot-paper-k1-0.01.csv".
    [[nodiscard]] QString tracePath(const ReproductionCase& c) const;
    /// The preset's scenario with the setting's overrides and the duration × durationScale.
    [[nodiscard]] core::Scenario scenario(const ReproductionCase& c, core::Scenario preset, double durationScale) const;
    /// The first thing wrong with the settings (an empty or repeated id, a non-positive
    /// S_scale, …), or empty.
    [[nodiscard]] QString problem() const;

private:
    std::vector<ReproductionSetting> settings_;
};

}  // namespace hsmc::report
