# SPDX-License-Identifier: MIT
# hsmc_studyplot: a robustness study's map (StudyMapPlot: a spectrogram of one metric over the
# grid, live in the lab and offscreen in `hsmc-cli study`) and its figures for files
# (StudyFigures: the three maps side by side, the Monte-Carlo histograms; PNG and SVG), and a
# tuning's figures (TuneFigures: convergence, Pareto front).
add_library(hsmc_studyplot STATIC
  StudyRaster.h StudyRaster.cpp
  StudyMapPlot.h StudyMapPlot.cpp
  FigureFiles.h FigureFiles.cpp
  StudyFigures.h StudyFigures.cpp
  TuneFigures.h TuneFigures.cpp
)
add_library(hsmc::studyplot ALIAS hsmc_studyplot)
target_include_directories(hsmc_studyplot PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_studyplot PUBLIC hsmc_core hsmc_tune Qt6::Widgets Qwt::Qwt PRIVATE hsmc_io hsmc_widgets Qt6::Svg)
set_target_properties(hsmc_studyplot PROPERTIES AUTOMOC ON)
hsmc_warnings(hsmc_studyplot)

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
  RobustnessWindow.h RobustnessWindow.cpp
)
set_target_properties(hsmc_robustness PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_robustness PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_robustness PUBLIC hsmc_studyplot hsmc_core hsmc_io hsmc_widgets Qt6::Widgets Qwt::Qwt)
hsmc_warnings(hsmc_robustness)
