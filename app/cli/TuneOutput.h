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

/// Writes tuned.json, evaluations.csv, pareto.csv (nsga2), convergence.png/.svg and pareto.png/.svg
/// (nsga2; with the GUI built) and report.md into dir (created when
/// missing). False with *error on the first failure.
bool writeTuneOutputs(const QString& dir, const TuneRun& run, QString* error);

}  // namespace hsmc::app
