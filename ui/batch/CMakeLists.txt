# hsmc_batch: many runs over every core (QtConcurrent); used by the CLI and the benchmarks.
add_library(hsmc_batch STATIC MonteCarlo.h MonteCarlo.cpp)
target_include_directories(hsmc_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hsmc_batch PUBLIC hsmc_core Qt6::Core Qt6::Concurrent)
hsmc_warnings(hsmc_batch)
