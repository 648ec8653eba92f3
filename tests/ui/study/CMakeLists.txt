# SPDX-License-Identifier: MIT
# tests/ui/study — a study's map on the offscreen platform.
include(HsmcTesting)
hsmc_add_test(studymapplot SOURCES tst_studymapplot.cpp LIBS hsmc_studyplot GUI LABELS widgets)
