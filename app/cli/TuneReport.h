// SPDX-License-Identifier: MIT
#pragma once
// report.md of `hsmc-cli tune`: the setup, the tuned gains against the paper's (and the preset's,
// when they differ) on the same cost, over the tuning draws (the tuner's evaluator) and over
// held-out draws of another seed (the study runner, on study files written beside the report).
#include "TuneOutput.h"

#include "study/StudySpec.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace hsmc::app {

struct TuneReport {
    QString text;                          ///< report.md
    std::vector<double> paperObjectives;   ///< the paper's gains' objectives on the tuning draws
    std::vector<core::StudySpec> heldOut;  ///< the held-out studies measured (empty: by the tuner)
    QStringList heldOutFiles;              ///< their file names, in the same order
};

/// Evaluates the gains and writes the report's text (figures: link the convergence and Pareto plots).
[[nodiscard]] TuneReport tuneReport(const TuneRun& run, bool figures);
/// The tuned controller(s) for people: "HRSMC", "HRFSMC", "HRSMC and HRFSMC (shared surfaces)".
[[nodiscard]] QString tunedWhat(const TuneRun& run);

}  // namespace hsmc::app
