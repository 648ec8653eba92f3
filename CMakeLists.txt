# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(hsmc-lab VERSION 0.2.0
        DESCRIPTION "HSMC Lab: hierarchical sliding mode control of under-actuated plants"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/packaging/cmake")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

option(HSMC_BUILD_GUI "Build the hsmc-lab GUI and its tests" ON)
option(HSMC_BUILD_TESTS "Build the QtTest suite" ON)
option(HSMC_BUILD_BENCH "Build hsmc-bench (needs Google Benchmark)" ON)
option(HSMC_BUILD_FUZZ "Build libFuzzer targets too (needs clang)" OFF)
set(HSMC_SANITIZE "" CACHE STRING "Sanitizer build: '', 'address' (ASan+UBSan) or 'thread' (TSan)")
include(HsmcWarnings)
include(HsmcSanitizers)
include(HsmcRelease)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent)
if(HSMC_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Svg PrintSupport)
  find_package(Qwt 6.3 REQUIRED)
endif()
qt_standard_project_setup()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
if(HSMC_BUILD_TESTS)
  enable_testing()
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_subdirectory(tests)
endif()

include(HsmcInstall)
