// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli reproduce`: the paper's figures, traces and a report with a verdict per claim
// (ui/report/Reproduce.h). Needs the GUI build (offscreen Qwt plots) and a QApplication.
#include <QStringList>

namespace hsmc::app {

/// Runs `hsmc-cli reproduce <args>`; returns the exit code (0, 1 unwritable output, 2 bad options).
int cmdReproduce(const QStringList& args);

/// Whether args (without the program name) ask for the reproduce command: main() then makes a
/// QApplication instead of a QCoreApplication.
[[nodiscard]] bool wantsReproduce(const QStringList& args);

}  // namespace hsmc::app
