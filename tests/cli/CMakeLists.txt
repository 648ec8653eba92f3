# SPDX-License-Identifier: MIT
hsmc_add_test(cli SOURCES tst_cli.cpp LIBS hsmc_core Qt6::Core)
target_compile_definitions(tst_cli PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>"
                                            HSMC_PRESETS_DIR="${CMAKE_SOURCE_DIR}/resources/presets")
add_dependencies(tst_cli hsmc-cli)
hsmc_add_test(cli_fuzzy SOURCES tst_cli_fuzzy.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_fuzzy PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_cli_fuzzy hsmc-cli)
hsmc_add_test(cli_kick SOURCES tst_cli_kick.cpp LIBS hsmc_core Qt6::Core)
target_compile_definitions(tst_cli_kick PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>"
                                                 HSMC_PRESETS_DIR="${CMAKE_SOURCE_DIR}/resources/presets")
add_dependencies(tst_cli_kick hsmc-cli)
hsmc_add_test(cli_study SOURCES tst_cli_study.cpp LIBS hsmc_core Qt6::Core)
target_compile_definitions(tst_cli_study PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_cli_study hsmc-cli)
hsmc_add_test(cli_study_shards SOURCES tst_cli_study_shards.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_study_shards PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_cli_study_shards hsmc-cli)
hsmc_add_test(cli_tune_merge SOURCES tst_cli_tune_merge.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_tune_merge PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_cli_tune_merge hsmc-cli)
hsmc_add_test(cli_compare SOURCES tst_cli_compare.cpp LIBS hsmc_core Qt6::Core)
target_compile_definitions(tst_cli_compare PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>"
                                                    HSMC_PRESETS_DIR="${CMAKE_SOURCE_DIR}/resources/presets"
                                                    HSMC_HELP_DIR="${CMAKE_SOURCE_DIR}/resources/help")
add_dependencies(tst_cli_compare hsmc-cli)
hsmc_add_test(cli_plants SOURCES tst_cli_plants.cpp LIBS hsmc_core Qt6::Core)
target_compile_definitions(tst_cli_plants PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_cli_plants hsmc-cli)
