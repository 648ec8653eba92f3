# SPDX-License-Identifier: MIT
# hsmc_add_test(<name> SOURCES <files…> LIBS <targets…> [GUI] [LABELS <labels…>] [TIMEOUT <s>])
# One QtTest executable per class under test (tests/<area>/tst_<name>.cpp), registered with ctest.
# GUI tests run on the offscreen platform so they need no display.
function(hsmc_add_test name)
  cmake_parse_arguments(T "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  set(target tst_${name})
  qt_add_executable(${target} ${T_SOURCES})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  target_link_libraries(${target} PRIVATE Qt6::Test ${T_LIBS})
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/common")  # Near.h
  hsmc_warnings(${target})
  add_test(NAME ${name} COMMAND ${target})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(env "")
  if(T_GUI)
    list(APPEND env "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}" ENVIRONMENT "${env}")
endfunction()
