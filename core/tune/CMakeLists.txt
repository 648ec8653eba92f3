# SPDX-License-Identifier: MIT
# hsmc_tune: gain optimisation with pagmo2 (Qt-free), kept apart from hsmc_core so that the core
# does not depend on pagmo.
find_package(Pagmo REQUIRED)
add_library(hsmc_tune STATIC
  TuneSpace.h TuneSpace.cpp
  TuneCost.h TuneCost.cpp
  TuneEvaluator.h TuneEvaluator.cpp
  TuneProblem.h TuneProblem.cpp
  TuneAlgorithmRun.h TuneAlgorithmRun.cpp
  Tuner.h Tuner.cpp
)
add_library(hsmc::tune ALIAS hsmc_tune)
target_include_directories(hsmc_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hsmc_tune PUBLIC hsmc_core Pagmo::pagmo)
hsmc_warnings(hsmc_tune)
