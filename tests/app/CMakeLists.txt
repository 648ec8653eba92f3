# SPDX-License-Identifier: MIT
# tests/app — the executables' own command lines. LabCommandLine is QtCore-only, so its test runs
# without the GUI; with the GUI it also drives the real hsmc-lab with no display at all.
hsmc_add_test(labcommandline SOURCES tst_labcommandline.cpp LIBS hsmc_labcommandline LABELS app cli)
target_compile_definitions(tst_labcommandline PRIVATE HSMC_EXPECTED_VERSION="${PROJECT_VERSION}"
                                                      HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>")
add_dependencies(tst_labcommandline hsmc-cli)
if(TARGET hsmc-lab)
  target_compile_definitions(tst_labcommandline PRIVATE HSMC_LAB_PATH="$<TARGET_FILE:hsmc-lab>")
  add_dependencies(tst_labcommandline hsmc-lab)
endif()
