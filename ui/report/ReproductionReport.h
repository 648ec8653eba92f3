// SPDX-License-Identifier: MIT
#pragma once
// The words of a reproduction's report: how it was run, a verdict per claim with its criterion
// and the numbers it was applied to, every case's metrics, the figures and the files — as a
// ReportDocument, so report.md and report.html are written from the same content.
#include "CaseRun.h"
#include "ReportDocument.h"
#include "ReproduceOptions.h"
#include "ReproductionPlan.h"
#include "ReproductionResult.h"

#include <QStringList>

#include <span>
#include <vector>

namespace hsmc::report {

class ReproductionReport {
public:
    /// runs: one per plan case, in plan order; outcomes: one per plan setting; files: the files
    /// written before the report (relative to the output folder); warnings: shown at the top;
    /// claims: every claim judged per setting on the seeds, with the grid run on gridSeeds.
    [[nodiscard]] static ReportDocument build(const ReproduceOptions& options, const ReproductionPlan& plan,
                                              std::span<const CaseRun> runs,
                                              const std::vector<SettingOutcome>& outcomes, const ClaimJudgement& claims,
                                              const std::vector<std::uint64_t>& gridSeeds, const QStringList& files,
                                              const QStringList& warnings);

    /// How to rerun, as the report quotes it: options.command, or one built from the options.
    [[nodiscard]] static QString command(const ReproduceOptions& options);
};

}  // namespace hsmc::report
