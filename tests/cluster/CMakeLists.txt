# SPDX-License-Identifier: MIT
# Studies on a real Slurm: a private single-node cluster started by the test itself (root, and the
# slurm-wlm and munge packages, which packaging/bootstrap.sh test installs; skipped otherwise).
# Labelled "cluster" so it can be run alone (-L cluster) or left out (-LE cluster).
add_test(NAME cluster_slurm_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_study.sh
                                          $<TARGET_FILE:hsmc-cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(cluster_slurm_study PROPERTIES LABELS "cluster" TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The scripts --slurm writes, run by bash as Slurm would run them, and its refusals: no Slurm needed.
add_test(NAME cluster_slurm_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_scripts.sh
                                            $<TARGET_FILE:hsmc-cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(cluster_slurm_scripts PROPERTIES LABELS "cluster;cli" TIMEOUT 120)
