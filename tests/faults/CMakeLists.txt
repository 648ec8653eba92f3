# SPDX-License-Identifier: MIT
# tests/faults: real faults on every write and read path (label `faults`): a full tmpfs (root),
# RLIMIT_FSIZE (any user), device nodes and FIFOs of the tests' own making, special-file inputs,
# over-budget runs, invalid JSON. Through the library functions the lab uses and through hsmc-cli.
hsmc_add_test(faults_files SOURCES tst_faults_files.cpp FaultEnv.h LIBS hsmc_io LABELS faults io)

hsmc_add_test(faults_cli SOURCES tst_faults_cli.cpp FaultEnv.h LIBS Qt6::Core LABELS faults cli)
set(faults_qwt "")
if(HSMC_BUILD_GUI)
  # hsmc-cli links Qwt there; run as another user it must be able to read it.
  set(faults_qwt "$<TARGET_FILE:Qwt::Qwt>")
endif()
target_compile_definitions(tst_faults_cli PRIVATE HSMC_CLI_PATH="$<TARGET_FILE:hsmc-cli>"
                           HSMC_QWT_LIBRARY="${faults_qwt}")
qt_add_resources(tst_faults_cli "faults_presets" PREFIX "/presets" BASE ${CMAKE_SOURCE_DIR}/resources/presets
                 FILES ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-paper-k1-0.01.json)
add_dependencies(tst_faults_cli hsmc-cli)
if(HSMC_BUILD_GUI)
  target_compile_definitions(tst_faults_cli PRIVATE HSMC_LAB_PATH="$<TARGET_FILE:hsmc-lab>")
  add_dependencies(tst_faults_cli hsmc-lab)
endif()

if(HSMC_BUILD_GUI)
  hsmc_add_test(faults_lab GUI SOURCES tst_faults_lab.cpp FaultEnv.h LIBS hsmc_ui LABELS faults)
endif()
