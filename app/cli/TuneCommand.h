// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli tune`: optimise a controller's gains with pagmo2 (core/tune/Tuner.h) on the nominal
// case or robustly over Monte-Carlo draws; writes DIR/tuned.json (a preset), DIR/evaluations.csv,
// DIR/pareto.csv (nsga2), DIR/convergence.png/.svg and DIR/pareto.png/.svg (nsga2; GUI builds)
// and DIR/report.md (tuned against the paper's gains on the tuning draws
// and on held-out draws). Progress on standard error; Ctrl+C stops and keeps the best so far.
// Exit codes as for every command: 0, 1 a file could not be written, 2 bad input.
#include <QStringList>

namespace hsmc::app {

/// True when args run `hsmc-cli tune` (its figures need a QApplication).
[[nodiscard]] bool wantsTune(const QStringList& args);

/// Runs `hsmc-cli tune <args>`; returns the exit code.
int cmdTune(const QStringList& args);

}  // namespace hsmc::app
