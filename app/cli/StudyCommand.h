// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli study STUDY --out DIR`: runs a robustness study (a study file, ui/io/StudyFile.h) cell
// by cell through core::runCells and writes into DIR: runs.csv (every cell's metrics),
// summary.json / .md / .html (success rates with Wilson intervals, McNemar's test, quantiles of
// each metric and of the paired difference with the Wilcoxon test), the maps of a grid study or
// the histograms of a Monte-Carlo one (PNG and SVG), and study.json (the study as run).
//
// Interruptible and resumable: SIGINT or SIGTERM stops it after the cells in flight, keeping
// DIR/runs.partial.csv (every finished cell); the same command continues from there. Exit codes
// as the other commands (CliCommands.h), and kExitInterrupted when stopped.
//
// `hsmc-cli study STUDY --cell I --out DIR` writes cell I's scenario as a preset (cell-I.json) and
// each lane's trace as `hsmc-cli run --csv` writes it (cell-I-<controller>.csv).
//
// On several machines: `--shard K/N` runs one shard of the study and `--missing-shards N` lists the
// shards not yet complete (StudyShards.h); `hsmc-cli study merge` combines them (StudyMerge.h) into
// the files above, written by the same code (StudyFinalFiles.h).
#include <QStringList>

namespace hsmc::app {

/// Stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's convention); what was done is kept.
inline constexpr int kExitInterrupted = 130;

int cmdStudy(const QStringList& args);

/// Whether args (without the program name) ask for the study command: main() then makes a
/// QApplication (the maps are Qwt plots rendered offscreen).
[[nodiscard]] bool wantsStudy(const QStringList& args);

}  // namespace hsmc::app
