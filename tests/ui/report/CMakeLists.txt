# SPDX-License-Identifier: MIT
# tests/ui/report — hsmc_report: the paper reproduction (figures, traces, report, verdicts).
include(HsmcTesting)
hsmc_add_test(reproduce SOURCES tst_reproduce.cpp LIBS hsmc_report Qt6::Svg GUI LABELS report)
