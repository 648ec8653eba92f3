# SPDX-License-Identifier: MIT
# hsmc_batch: many runs over every core (std::thread); used by the benchmarks and batch studies.
add_library(hsmc_batch STATIC MonteCarlo.h MonteCarlo.cpp)
target_include_directories(hsmc_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(hsmc_batch PUBLIC hsmc_core PRIVATE Threads::Threads)
hsmc_warnings(hsmc_batch)
