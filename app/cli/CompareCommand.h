// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli compare`: one scenario (a plant's default case, or a preset) under several
// controllers — by default every one the lab knows (core::controllerKinds()) — each on its own
// copy of the plant with the same x0 and disturbance; writes DIR/comparison.md (the metrics
// table), DIR/comparison.csv and the figures (PNG and SVG, offscreen Qwt plots, hence the GUI
// build and a QApplication, like reproduce). Help ▸ The controllers compared is this command's
// output for the paper's plants.
//
// Progress on standard error, one line per run, as reproduce writes it:
//   --progress text (default)  [done/total] what
//   --progress json            {"done":…,"total":…,"what":…}, last {"status":…,"out":…,"message":…}
//   --progress none (--quiet)  nothing but errors
// Ctrl+C (SIGINT, SIGTERM) stops the run in progress; nothing is written and the exit code is 130.
#include <QStringList>

namespace hsmc::app {

/// Runs `hsmc-cli compare <args>`; returns the exit code (0, 1 unwritable output, 2 bad options, 130 stopped).
int cmdCompare(const QStringList& args);

/// Whether args (without the program name) ask for the compare command (main() then makes a QApplication).
[[nodiscard]] bool wantsCompare(const QStringList& args);

}  // namespace hsmc::app
