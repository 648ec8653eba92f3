# SPDX-License-Identifier: MIT
hsmc_add_test(studystats SOURCES tst_studystats.cpp LIBS hsmc_core LABELS study)
hsmc_add_test(studyspec SOURCES tst_studyspec.cpp LIBS hsmc_core LABELS study)
hsmc_add_test(studyrunner SOURCES tst_studyrunner.cpp LIBS hsmc_core LABELS study threads)
