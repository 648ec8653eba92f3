# SPDX-License-Identifier: MIT
hsmc_add_test(tunespace SOURCES tst_tunespace.cpp LIBS hsmc_tune LABELS tune)
hsmc_add_test(tuner SOURCES tst_tuner.cpp LIBS hsmc_tune LABELS tune threads)
