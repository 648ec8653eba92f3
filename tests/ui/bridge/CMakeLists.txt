# SPDX-License-Identifier: MIT
# tests/ui/bridge — headless (QTEST_GUILESS_MAIN). Label "bridge" runs them alone:
#   ctest -L bridge      (the TSan build runs the same tests: -DHSMC_SANITIZE=thread)
include(HsmcTesting)
hsmc_add_test(simulationbridge SOURCES tst_simulationbridge.cpp LIBS hsmc_bridge LABELS bridge threads TIMEOUT 120)
# TSan runs use packaging/sanitizers/tsan.supp (set by bootstrap.sh test --sanitize thread).
hsmc_add_test(bridgestress SOURCES tst_bridgestress.cpp LIBS hsmc_bridge LABELS bridge threads TIMEOUT 600)
