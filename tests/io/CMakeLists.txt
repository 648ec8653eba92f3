# tests/io: presets and trace export (headless, QtCore only).
hsmc_add_test(preset SOURCES tst_preset.cpp ScenarioCompare.h LIBS hsmc_io LABELS io)
