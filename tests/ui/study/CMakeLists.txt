# SPDX-License-Identifier: MIT
# tests/ui/study: the lab's Robustness window
hsmc_add_test(robustnesswindow SOURCES tst_robustnesswindow.cpp LIBS hsmc_ui GUI LABELS ui study gui)
