# SPDX-License-Identifier: MIT
# ui/lab — hsmc_ui: the lab window (plots, parameter panel, metrics) on top of the bridge and
# the widgets and the presets (hsmc_io).
add_library(hsmc_ui STATIC
  TraceBuffer.h TraceBuffer.cpp
  PlotPanel.h PlotPanel.cpp
  ParameterSlider.h ParameterSlider.cpp
  ParameterPanel.h ParameterPanel.cpp
  MetricsTable.h MetricsTable.cpp
  RunRecorder.h RunRecorder.cpp
  PlotExport.h PlotExport.cpp
  LabWindow.h LabWindow.cpp LabWindowFiles.cpp
)
set_target_properties(hsmc_ui PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
# Presets, the run's CSV and the session need hsmc_io (always built: ui/io comes before the GUI).
target_link_libraries(hsmc_ui PUBLIC hsmc_core hsmc_bridge hsmc_widgets hsmc_io Qt6::Widgets Qwt::Qwt
                              PRIVATE Qt6::Svg)
target_compile_definitions(hsmc_ui PUBLIC HSMC_HAVE_PRESETS=1)
hsmc_warnings(hsmc_ui)
