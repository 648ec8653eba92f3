# SPDX-License-Identifier: MIT
# tests/ui/report — hsmc_report: the paper reproduction (runs, figures, traces, report, verdicts).
include(HsmcTesting)
hsmc_add_test(reproduce SOURCES tst_reproduce.cpp LIBS hsmc_report LABELS report)
hsmc_add_test(caserun SOURCES tst_caserun.cpp LIBS hsmc_report LABELS report threads)
hsmc_add_test(reportdocument SOURCES tst_reportdocument.cpp LIBS hsmc_report Qt6::Gui GUI LABELS report)
hsmc_add_test(reproductionrunner SOURCES tst_reproductionrunner.cpp LIBS hsmc_report Qt6::Svg GUI LABELS report gui)
hsmc_add_test(reproductiondialog SOURCES tst_reproductiondialog.cpp LIBS hsmc_report GUI LABELS report gui)
hsmc_add_test(clireproduce SOURCES tst_clireproduce.cpp LIBS Qt6::Core LABELS report cli)
target_compile_definitions(tst_clireproduce PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_clireproduce hsmc-cli)
# The README's verdict table against a full-length `hsmc-cli reproduce` (written to a temporary folder).
hsmc_add_test(readmeverdicts SOURCES tst_readmeverdicts.cpp LIBS Qt6::Core LABELS report cli TIMEOUT 900)
target_compile_definitions(tst_readmeverdicts PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>"
                                                      HSMC_README_PATH="${PROJECT_SOURCE_DIR}/README.md")
add_dependencies(tst_readmeverdicts hsmc-cli)
