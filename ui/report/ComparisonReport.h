// SPDX-License-Identifier: MIT
#pragma once
// What `hsmc-cli compare` writes from its runs (core/batch/ControllerComparison.h): the metrics
// table — one row per controller: settling time, IAE of each position, peak |u|, ∫u², chattering,
// whether it fell — as Markdown (comparison.md) and CSV (comparison.csv), and the figures (each
// position and the input u against time, every controller in its own colour).
//
// The table's numbers are printed with the decimals `hsmc-cli run` prints them with, so a row
// reads the same as that controller's `run` of the same scenario.
#include "FigureRenderer.h"
#include "batch/ControllerComparison.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <span>
#include <vector>

namespace hsmc::report {

/// One figure of a comparison and the file name (without extension) it is written under.
struct ComparisonFigure {
    QString baseName;  ///< e.g. "comparison_x1"
    FigureSpec spec;
};

class ComparisonReport {
public:
    /// command: the command line that made the runs, quoted on the page so it can be rerun.
    ComparisonReport(const core::Scenario& s, std::vector<core::ComparisonRun> runs, QString command);

    /// The table's header, units included ("settling time [s]", "IAE x1 [rad·s]", …).
    [[nodiscard]] QStringList header() const;
    /// One row per run, in run order, as the page shows them.
    [[nodiscard]] std::vector<QStringList> rows() const;
    /// The page: what ran, the table, why a run stopped, the figures (PNG files beside it).
    [[nodiscard]] QString markdown(const std::vector<ComparisonFigure>& figures) const;
    /// The same table with full precision (NaN: an empty cell) and each run's stop message.
    [[nodiscard]] QByteArray csv() const;
    /// Each position and the input u against time, every controller overlaid.
    [[nodiscard]] std::vector<ComparisonFigure> figures() const;
    /// How many runs did not reach the scenario's duration (fell, diverged, singular, refused).
    [[nodiscard]] int stopped() const;

private:
    [[nodiscard]] QString scenarioText() const;
    core::Scenario scenario_;
    std::shared_ptr<const core::Plant> plant_;
    std::vector<core::ComparisonRun> runs_;
    QString command_;
};

}  // namespace hsmc::report
