// SPDX-License-Identifier: MIT
#pragma once
// "Reproduce the paper": runs the paper's cases (help: conventions.md) under the default settings (mismatch
// sgn, S_scale 1) and the paper-like ones (mismatch none, S_scale 0.001) — the eight built-in
// presets — and writes into one directory
//   report.md, report.html                      metrics per case, a verdict per claim (help: figures.md)
//   <setting>/<preset>.csv                      every run's trace (ui/io TraceExport format)
//   <setting>/figNN_<plant>_<quantity>_<k1>.png/.svg   the paper's Figures 7–13 and 15–23
// with <setting> = "default" or "paper-like". Every file goes through QSaveFile.
//
// Threads: call from the GUI thread (figures are offscreen QwtPlots; a QApplication must exist,
// the offscreen platform will do). The simulations run on the global thread pool; the progress
// callback is called on the calling thread.
#include "Claims.h"
#include "FigureRenderer.h"

#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace hsmc::report {

struct ReproduceOptions {
    QString outDir;              ///< created if missing
    double durationScale = 1.0;  ///< each case runs for its paper duration × this (0 < x ≤ 100)
    FigureSize figureSize;       ///< PNG size in pixels and the DPI that sizes fonts and lines
    bool svg = true;             ///< also write each figure as SVG
    bool parallel = true;        ///< run the cases on the global thread pool
    QString command;             ///< how to rerun, quoted in the report; empty: built from the options
};

/// One setting's outcome, for a caller that shows it without parsing the report.
struct SettingOutcome {
    QString id;  ///< "default" or "paper-like"
    SettingMetrics metrics;
    std::vector<Verdict> verdicts;  ///< C1..C5
};

struct ReproduceResult {
    enum class Error { None, BadOptions, Io };
    Error error = Error::None;
    QString message;    ///< set when error != None: what went wrong, naming the file
    QStringList files;  ///< every file written, relative to outDir, in writing order
    std::vector<SettingOutcome> settings;
    QStringList warnings;  ///< e.g. a run that diverged (its trace is written up to then)
    [[nodiscard]] bool ok() const { return error == Error::None; }
};

/// done of total steps finished; what = the step just finished, for a status line.
using ProgressCallback = std::function<void(int done, int total, const QString& what)>;

/// The paper's durations scaled by --short.
inline constexpr double kShortDurationScale = 0.2;

[[nodiscard]] ReproduceResult reproduce(const ReproduceOptions& options, const ProgressCallback& progress = {});

/// The files reproduce() writes for these options (relative to outDir), in writing order.
[[nodiscard]] QStringList expectedFiles(const ReproduceOptions& options);

}  // namespace hsmc::report
