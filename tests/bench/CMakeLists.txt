# hsmc-bench: benchmarks (Google Benchmark), never run by ctest: timing is not a test.
find_package(benchmark REQUIRED)
set(bench_sources bench_main.cpp BenchCommon.h bench_core.cpp)
add_executable(hsmc-bench ${bench_sources})
set_target_properties(hsmc-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(hsmc-bench PRIVATE hsmc_core hsmc_batch benchmark::benchmark)
hsmc_warnings(hsmc-bench)
