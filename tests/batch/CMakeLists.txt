# SPDX-License-Identifier: MIT
hsmc_add_test(batch SOURCES tst_batch.cpp LIBS hsmc_core LABELS batch threads)
hsmc_add_test(batchkernel SOURCES tst_batchkernel.cpp LIBS hsmc_core LABELS batch threads)
