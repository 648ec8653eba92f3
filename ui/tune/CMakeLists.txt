# SPDX-License-Identifier: MIT
# hsmc_tunewindow: the lab's Tune window (form, tuning job on a worker thread, best-cost curve,
# Pareto scatter, the chosen point) on top of hsmc_tune. Knows the lab only through TuneWindow::Host.
add_library(hsmc_tunewindow STATIC
  TuneJob.h TuneJob.cpp
  TuneForm.h TuneForm.cpp
  TuneConvergencePlot.h TuneConvergencePlot.cpp
  TuneParetoPlot.h TuneParetoPlot.cpp
  TunePointPanel.h TunePointPanel.cpp
  TuneWindow.h TuneWindow.cpp
)
set_target_properties(hsmc_tunewindow PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_tunewindow PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_tunewindow PUBLIC hsmc_tune hsmc_core Qt6::Widgets Qwt::Qwt)
hsmc_warnings(hsmc_tunewindow)
