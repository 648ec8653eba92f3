// SPDX-License-Identifier: MIT
#pragma once
// The files `hsmc-cli tune` writes into its output directory, each through io::SafeFile.
#include "tune/Tuner.h"

#include <QString>

namespace hsmc::app {

struct TuneRun {
    core::TuneSetup setup;
    core::TuneResult result;
    QString controller;  ///< the tuned lane's controller id
    double wallSeconds = 0.0;
};

/// "pareto/point-001.json": the preset of the front's point of rank (1-based) among points.
QString paretoPresetName(std::size_t rank, std::size_t points);

/// Writes tuned.json, evaluations.csv, pareto.csv and pareto/point-NNN.json (nsga2), convergence.png/.svg and
/// pareto.png/.svg (nsga2; with the GUI built) and report.md into dir (created when missing). False with *error on the
/// first failure.
bool writeTuneOutputs(const QString& dir, const TuneRun& run, QString* error);

}  // namespace hsmc::app
