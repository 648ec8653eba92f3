# tests/ui/bridge — headless (QTEST_GUILESS_MAIN). Label "bridge" runs them alone:
#   ctest -L bridge      (the TSan build runs the same tests: -DHSMC_SANITIZE=thread)
include(HsmcTesting)
hsmc_add_test(realtimepacer SOURCES tst_realtimepacer.cpp LIBS hsmc_bridge LABELS bridge threads)
hsmc_add_test(simulationbridge SOURCES tst_simulationbridge.cpp LIBS hsmc_bridge LABELS bridge threads TIMEOUT 120)
if(HSMC_SANITIZE STREQUAL "thread")
  foreach(t realtimepacer simulationbridge)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT
                 "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1 suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
  endforeach()
endif()
hsmc_add_test(bridgestress SOURCES tst_bridgestress.cpp LIBS hsmc_bridge LABELS bridge threads TIMEOUT 600)
