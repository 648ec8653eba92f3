# SPDX-License-Identifier: MIT
# tests/ui/study — a study's map on the offscreen platform, and the lab's Robustness window.
include(HsmcTesting)
hsmc_add_test(studymapplot SOURCES tst_studymapplot.cpp LIBS hsmc_studyplot GUI LABELS widgets)
hsmc_add_test(robustnesswindow SOURCES tst_robustnesswindow.cpp LIBS hsmc_ui GUI LABELS ui study gui)
