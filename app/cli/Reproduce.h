// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli reproduce`: the paper's figures, traces and a report with a verdict per claim,
// through the same ReproductionRunner as the lab (ui/report). Needs the GUI build (offscreen Qwt
// plots) and a QApplication.
//
// Progress goes to standard error, one line per step, in a fixed form a script can read:
//   --progress text (default)   [done/total] what            e.g. "[ 12/51] drew default/fig07_…"
//   --progress json             {"done":12,"total":51,"what":"drew default/fig07_…"}
//                               and last {"status":"succeeded"|"cancelled"|"failed","out":…,
//                               "report":…,"message":…}
//   --progress none (--quiet)   nothing but errors and warnings
#include <QStringList>

namespace hsmc::app {

/// Runs `hsmc-cli reproduce <args>`; returns the exit code (0, 1 unwritable output, 2 bad options).
int cmdReproduce(const QStringList& args);

/// Whether args (without the program name) ask for the reproduce command: main() then makes a
/// QApplication instead of a QCoreApplication.
[[nodiscard]] bool wantsReproduce(const QStringList& args);

}  // namespace hsmc::app
