# SPDX-License-Identifier: MIT
hsmc_add_test(batch SOURCES tst_batch.cpp LIBS hsmc_core LABELS batch threads)
