# SPDX-License-Identifier: MIT
# hsmc_robustness: the lab's Robustness window (form, study job, maps, distributions, summary,
# exports) on top of hsmc_studyplot. Knows the lab only through RobustnessWindow::Host.
add_library(hsmc_robustness STATIC
  StudyText.h StudyText.cpp
  StudyJob.h StudyJob.cpp
  StudyForm.h StudyForm.cpp
  RobustnessMaps.h RobustnessMaps.cpp
  DistributionsView.h DistributionsView.cpp
  StudySummaryPanel.h StudySummaryPanel.cpp
  StudyTableCsv.h StudyTableCsv.cpp
  StudyMapsExport.h StudyMapsExport.cpp
  RobustnessWindow.h RobustnessWindow.cpp
)
set_target_properties(hsmc_robustness PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_robustness PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_robustness PUBLIC hsmc_studyplot hsmc_core hsmc_io hsmc_widgets Qt6::Widgets Qwt::Qwt
                                      PRIVATE Qt6::Svg)
hsmc_warnings(hsmc_robustness)
