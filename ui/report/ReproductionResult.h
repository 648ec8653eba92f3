// SPDX-License-Identifier: MIT
#pragma once
// How a reproduction ended (ReproductionRunner::finished): succeeded, cancelled or failed with a
// message, where its files are, and each setting's metrics and verdicts for a caller that shows
// them without reading the report.
#include "ClaimJudgement.h"
#include "Claims.h"

#include <QMetaType>
#include <QString>
#include <QStringList>

#include <vector>

namespace hsmc::report {

/// One setting's outcome.
struct SettingOutcome {
    QString id;  ///< the setting's id: "default", "paper-like"
    SettingMetrics metrics;
    std::vector<Verdict> verdicts;  ///< judgeClaims(metrics) on this setting's own run (the figures' seed)
};

struct ReproductionResult {
    enum class Status { Succeeded, Cancelled, Failed };
    /// Why a run failed: the options (exit code 2 for the CLI) or a file (exit code 1).
    enum class Failure { None, BadOptions, Io };

    Status status = Status::Failed;
    Failure failure = Failure::None;
    QString message;         ///< what went wrong, naming the option or the file; for a cancel, what is left
    QString outDir;          ///< the output folder as given
    QString reportPath;      ///< outDir/report.md, set on success only
    QString htmlReportPath;  ///< outDir/report.html, set on success only
    QStringList files;       ///< every file written, relative to outDir, in writing order
    QStringList warnings;    ///< e.g. a run that stopped early (its trace is written up to then)
    std::vector<SettingOutcome> settings;  ///< set on success
    ClaimJudgement claims;                 ///< set on success: every claim per setting, seeds and grid
    QString claimsPath;                    ///< outDir/claims.json, set on success only

    [[nodiscard]] bool succeeded() const { return status == Status::Succeeded; }
};

}  // namespace hsmc::report

Q_DECLARE_METATYPE(hsmc::report::ReproductionResult)
