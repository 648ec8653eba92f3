// SPDX-License-Identifier: MIT
#pragma once
// Simulation ▸ Reproduce the paper's figures: ui/report's ReproductionDialog, in-process (its
// runner works on its own threads behind a non-modal progress dialog, so the lab keeps running),
// asking its questions through the lab's prompts so a test can answer them; how it ended goes to
// the status bar too. GUI thread only.
#include "LabPrompts.h"

class QStatusBar;
class QWidget;

namespace hsmc::ui {

/// Starts the reproduction for window (or raises the one running for it).
void startPaperReproduction(QWidget* window, const LabPrompts& prompts, QStatusBar* status);

}  // namespace hsmc::ui
