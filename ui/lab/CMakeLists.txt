# ui/lab — hsmc_ui: the lab window (plots, parameter panel, metrics) on top of the bridge and
# the widgets. Presets (hsmc_io) are optional: without them --preset and File ▸ Open are disabled.
add_library(hsmc_ui STATIC
  TraceBuffer.h TraceBuffer.cpp
  PlotPanel.h PlotPanel.cpp
  ParameterSlider.h ParameterSlider.cpp
  ParameterPanel.h ParameterPanel.cpp
  MetricsTable.h MetricsTable.cpp
  LabWindow.h LabWindow.cpp
)
set_target_properties(hsmc_ui PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_ui PUBLIC hsmc_core hsmc_bridge hsmc_widgets Qt6::Widgets Qwt::Qwt)
if(TARGET hsmc_io)
  target_link_libraries(hsmc_ui PUBLIC hsmc_io)
  target_compile_definitions(hsmc_ui PUBLIC HSMC_HAVE_PRESETS=1)
endif()
hsmc_warnings(hsmc_ui)
