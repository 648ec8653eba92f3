// SPDX-License-Identifier: MIT
#pragma once
// Shared by the GUI benchmark sources: the one QApplication, on the offscreen platform.
class QApplication;

namespace hsmc::bench {

/// Created on first use (offscreen, its size-hint chatter silenced), never destroyed.
QApplication& guiApp();

}  // namespace hsmc::bench
