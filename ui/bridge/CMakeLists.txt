# SPDX-License-Identifier: MIT
# ui/bridge — hsmc_bridge: the Qt face of core's SimulationWorker (the simulation thread, its
# command queue, sample ring and pacer live in core/sim). QtCore only (no widgets), so it can be
# tested with QTEST_GUILESS_MAIN.
add_library(hsmc_bridge STATIC
  SimulationBridge.h SimulationBridge.cpp
)
set_target_properties(hsmc_bridge PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hsmc_bridge PUBLIC hsmc_core Qt6::Core)
hsmc_warnings(hsmc_bridge)
