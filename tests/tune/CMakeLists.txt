# SPDX-License-Identifier: MIT
hsmc_add_test(tunespace SOURCES tst_tunespace.cpp LIBS hsmc_tune LABELS tune)
hsmc_add_test(tunealgorithms SOURCES tst_tunealgorithms.cpp LIBS hsmc_tune LABELS tune)
hsmc_add_test(tuner SOURCES tst_tuner.cpp LIBS hsmc_tune LABELS tune threads)
hsmc_add_test(cli_tune SOURCES tst_cli_tune.cpp LIBS Qt6::Core LABELS tune cli)
target_compile_definitions(tst_cli_tune PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_cli_tune hsmc-cli)
if(HSMC_BUILD_GUI)
  # hsmc-cli draws the tuning's figures only when built with the GUI.
  target_compile_definitions(tst_cli_tune PRIVATE HSMC_CLI_HAS_FIGURES=1)
endif()
hsmc_add_test(tunehooks SOURCES tst_tunehooks.cpp LIBS hsmc_tune LABELS tune)
