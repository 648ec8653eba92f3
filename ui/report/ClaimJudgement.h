// SPDX-License-Identifier: MIT
#pragma once
// Every claim of claimTable() judged for each setting of a reproduction on several disturbance
// seeds, and, for each claim, on a grid of settings — mismatch term {sgn, sat, none} × S_scale
// {1, 0.1, 0.01, 0.001} on the default presets — so that where a claim fails the report can say
// which settings make it hold (found by running them). Pure: the metrics in, the verdicts out;
// claims.json is written from it.
#include "Claims.h"
#include "control/ControllerParams.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <span>
#include <vector>

namespace hsmc::report {

struct GridPoint {
    core::MismatchTerm mismatch = core::MismatchTerm::Sgn;
    double sScale = 1.0;
    [[nodiscard]] QString text() const;  ///< "mismatch sat, S_scale 0.01"
    [[nodiscard]] QString id() const;    ///< "sat-0.01" (a folder-safe name)
};
/// The 12 points, mismatch-major: sgn × {1, 0.1, 0.01, 0.001}, then sat, then none.
[[nodiscard]] std::span<const GridPoint> claimGrid();

struct GridVerdict {
    GridPoint point;
    SeededVerdict verdict;
};

/// One claim under one setting.
struct JudgedClaim {
    std::size_t claim = 0;  ///< index into claimTable()
    QString setting;        ///< "default", "paper-like"
    SeededVerdict verdict;
    std::vector<GridVerdict> grid;  ///< one per claimGrid() point (empty when no grid was run)
    [[nodiscard]] const ClaimSpec& spec() const { return claimTable()[claim]; }
    /// The grid points where the claim is reproduced on every seed.
    [[nodiscard]] QStringList holdsAt() const;
};

struct ClaimJudgementInput {
    QStringList settings;                              ///< the judged settings' ids
    std::vector<std::vector<std::uint64_t>> seeds;     ///< [setting][i]: the seeds it was run with
    std::vector<std::vector<SettingMetrics>> metrics;  ///< [setting][i]: its metrics on seeds[setting][i]
    std::vector<std::uint64_t> gridSeeds;              ///< the seeds every grid point was run with
    std::vector<std::vector<SettingMetrics>> grid;     ///< [claimGrid() point][i], or empty: no grid
};

struct ClaimJudgement {
    std::vector<JudgedClaim> claims;  ///< setting-major, then claimTable() order
    [[nodiscard]] const JudgedClaim* find(const QString& id, const QString& setting) const;
    /// claims.json: a list of objects (id, sentence, setting, comparator, criterion, verdict,
    /// measured per seed, the grid and where the claim holds on it).
    [[nodiscard]] QByteArray toJson() const;
};

[[nodiscard]] ClaimJudgement judgeAll(const ClaimJudgementInput& in);

}  // namespace hsmc::report
