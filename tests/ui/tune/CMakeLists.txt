# SPDX-License-Identifier: MIT
# tests/ui/tune — the lab's Tune window on the offscreen platform, with the lab beside it.
include(HsmcTesting)
hsmc_add_test(tunewindow SOURCES tst_tunewindow.cpp LIBS hsmc_ui GUI LABELS ui tune gui)
