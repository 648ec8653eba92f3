# SPDX-License-Identifier: MIT
# tests/io: presets and trace export (headless, QtCore only).
hsmc_add_test(preset SOURCES tst_preset.cpp ScenarioCompare.h TestFiles.h LIBS hsmc_io LABELS io)
# Committed presets of older schemas, for the migration tests.
target_compile_definitions(tst_preset PRIVATE HSMC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
hsmc_add_test(trace_export SOURCES tst_trace_export.cpp ScenarioCompare.h TestFiles.h LIBS hsmc_io LABELS io)
