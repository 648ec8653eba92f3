# SPDX-License-Identifier: MIT
# tests/ui/lab
hsmc_add_test(tracebuffer SOURCES tst_tracebuffer.cpp LIBS hsmc_ui LABELS ui lab)
hsmc_add_test(labwindow SOURCES tst_labwindow.cpp LIBS hsmc_ui GUI LABELS ui lab gui)
hsmc_add_test(longrun SOURCES tst_longrun.cpp LIBS hsmc_ui GUI LABELS ui soak TIMEOUT 1500)
hsmc_add_test(labfiles SOURCES tst_labfiles.cpp LIBS hsmc_ui GUI LABELS ui lab gui)
hsmc_add_test(labexport SOURCES tst_labexport.cpp LIBS Qt6::Gui LABELS ui lab)
target_compile_definitions(tst_labexport PRIVATE HSMC_LAB_PATH="$<TARGET_FILE:hsmc-lab>")
add_dependencies(tst_labexport hsmc-lab)
