# SPDX-License-Identifier: MIT
# ui/bridge — hsmc_bridge: the simulation thread, its command queue, the sample ring and the
# real-time pacer. QtCore only (no widgets), so it can be tested with QTEST_GUILESS_MAIN.
find_package(Threads REQUIRED)
add_library(hsmc_bridge STATIC
  SimulationBridge.h SimulationBridge.cpp
  RealtimePacer.h RealtimePacer.cpp
)
set_target_properties(hsmc_bridge PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hsmc_bridge PUBLIC hsmc_core Qt6::Core Boost::headers PRIVATE Threads::Threads)
hsmc_warnings(hsmc_bridge)
