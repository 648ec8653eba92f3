# SPDX-License-Identifier: MIT
hsmc_add_test(montecarlo SOURCES tst_montecarlo.cpp LIBS hsmc_batch LABELS batch threads)
