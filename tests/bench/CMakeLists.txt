# SPDX-License-Identifier: MIT
# hsmc-bench: benchmarks (Google Benchmark), never run by ctest: timing is not a test.
find_package(benchmark REQUIRED)
set(bench_sources bench_main.cpp BenchCommon.h bench_core.cpp bench_study.cpp bench_batch.cpp)
# The dashboard cases need the widgets; without the GUI they are simply not there.
if(HSMC_BUILD_GUI)
  list(APPEND bench_sources BenchGui.h bench_gui.cpp bench_robustness.cpp)
endif()
add_executable(hsmc-bench ${bench_sources})
set_target_properties(hsmc-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(hsmc-bench PRIVATE hsmc_core benchmark::benchmark)
# The study grids (PendubotGrids.h) are shared with the batch tests.
target_include_directories(hsmc-bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/common")
if(HSMC_BUILD_GUI)
  target_link_libraries(hsmc-bench PRIVATE hsmc_ui)
endif()
hsmc_warnings(hsmc-bench)
