# tests/io: presets and trace export (headless, QtCore only).
hsmc_add_test(preset SOURCES tst_preset.cpp ScenarioCompare.h TestFiles.h LIBS hsmc_io LABELS io)
hsmc_add_test(trace_export SOURCES tst_trace_export.cpp ScenarioCompare.h TestFiles.h LIBS hsmc_io LABELS io)
