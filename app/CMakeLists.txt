# SPDX-License-Identifier: MIT
# Thin mains: hsmc-cli (headless runs) and hsmc-lab (the GUI).
# hsmc-cli's option reading (run and bounds into a checked scenario), QtCore only and with no
# output: the command links it, and so does a fuzz target.
add_library(hsmc_clirequest STATIC cli/RunRequest.h cli/RunRequest.cpp cli/TruePlantOptions.h cli/TruePlantOptions.cpp cli/OptionValues.h cli/OptionValues.cpp
                                   cli/KickOption.h cli/KickOption.cpp)
target_include_directories(hsmc_clirequest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(hsmc_clirequest PUBLIC hsmc_core hsmc_io Qt6::Core)
hsmc_warnings(hsmc_clirequest)

qt_add_executable(hsmc-cli cli/main.cpp cli/CliCommands.h cli/CliCommands.cpp cli/DeviceStreamBuf.h
                          cli/Console.h cli/Console.cpp
                          cli/Reproduce.h cli/Reproduce.cpp cli/CompareCommand.h cli/CompareCommand.cpp
                          cli/FuzzyCommand.h cli/FuzzyCommand.cpp
                          cli/TraceRun.h cli/TraceRun.cpp cli/StopSignals.h cli/StopSignals.cpp
                          cli/StudyCommand.h cli/StudyCommand.cpp cli/StudyPartialFile.h cli/StudyPartialFile.cpp
                          cli/StudyProgress.h cli/StudyProgress.cpp
                          cli/StudySummaryFiles.h cli/StudySummaryFiles.cpp cli/StudyFinalFiles.h
                          cli/StudyFinalFiles.cpp cli/StudyCellRun.h cli/StudyCellRun.cpp cli/StudyShards.h
                          cli/StudyShards.cpp cli/StudyMerge.h cli/StudyMerge.cpp
                          cli/TuneCommand.h cli/TuneCommand.cpp cli/TuneOutput.h cli/TuneOutput.cpp cli/TuneReport.h cli/TuneReport.cpp
                          cli/TuneMerge.h cli/TuneMerge.cpp cli/TuneExport.h cli/TuneExport.cpp cli/SlurmSubmit.h cli/SlurmSubmit.cpp
                          cli/SlurmCommands.h cli/SlurmCommands.cpp)
target_link_libraries(hsmc-cli PRIVATE hsmc_clirequest hsmc_core hsmc_tune hsmc_io Qt6::Core)
if(HSMC_BUILD_GUI)
  # reproduce draws its figures with offscreen Qwt plots; without the GUI it says it needs it.
  target_link_libraries(hsmc-cli PRIVATE hsmc_report hsmc_studyplot Qt6::Widgets)
  target_compile_definitions(hsmc-cli PRIVATE HSMC_CLI_HAVE_REPORT=1 HSMC_CLI_HAVE_STUDYPLOT=1)
endif()
target_compile_definitions(hsmc-cli PRIVATE HSMC_VERSION="${PROJECT_VERSION}")
hsmc_warnings(hsmc-cli)

# hsmc-lab's command line, QtCore only: read before the GUI application exists, so --help and
# --version need no display; a test (and a fuzz target) link it without the GUI.
add_library(hsmc_labcommandline STATIC lab/LabCommandLine.h lab/LabCommandLine.cpp)
target_include_directories(hsmc_labcommandline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lab)
target_link_libraries(hsmc_labcommandline PUBLIC Qt6::Core PRIVATE hsmc_core)
hsmc_warnings(hsmc_labcommandline)

if(HSMC_BUILD_GUI)
  qt_add_executable(hsmc-lab lab/main.cpp)
  target_link_libraries(hsmc-lab PRIVATE hsmc_ui hsmc_labcommandline)
  target_compile_definitions(hsmc-lab PRIVATE HSMC_LAB_VERSION="${PROJECT_VERSION}")
  set_target_properties(hsmc-lab PROPERTIES WIN32_EXECUTABLE ON MACOSX_BUNDLE ON)
  hsmc_warnings(hsmc-lab)
endif()
