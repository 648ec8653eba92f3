# SPDX-License-Identifier: MIT
# tests/io: presets and trace export (headless, QtCore only).
hsmc_add_test(preset SOURCES tst_preset.cpp ScenarioCompare.h TestFiles.h LIBS hsmc_io LABELS io)
# Committed presets of older schemas, for the migration tests.
target_compile_definitions(tst_preset PRIVATE HSMC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
hsmc_add_test(presetbaselines SOURCES tst_presetbaselines.cpp ScenarioCompare.h LIBS hsmc_io LABELS io)
hsmc_add_test(trace_export SOURCES tst_trace_export.cpp ScenarioCompare.h TestFiles.h LIBS hsmc_io LABELS io)
hsmc_add_test(fuzzygainfiles SOURCES tst_fuzzygainfiles.cpp LIBS hsmc_io LABELS io)
# The exports checked by Debian's fuzzylite command line (skipped where it is not installed).
hsmc_add_test(fuzzylite SOURCES tst_fuzzylite.cpp LIBS hsmc_core Qt6::Core LABELS io)
hsmc_add_test(studyfile SOURCES tst_studyfile.cpp LIBS hsmc_io LABELS io)
