# SPDX-License-Identifier: MIT
# Fuzz targets. In an ordinary build each is linked with replay_main.cpp and run by ctest over
# its seed corpus and regressions (corpus/<target>/, regressions/<target>/). With
# HSMC_BUILD_FUZZ=ON and clang, each is also built as a libFuzzer binary (bootstrap.sh fuzz;
# bootstrap.sh fuzz --ci is the fixed-seed, fixed-count run of .ci/run). The list and each
# target's -max_len and run count are in packaging/bootstrap.sh (fuzz_targets): a target added here
# goes there too, or CI does not fuzz it.
set(fuzz_targets parselist csv preset fuzzygain csvpreset cliopts labcli session simulate)
set(fuzz_libs_parselist hsmc_core)
set(fuzz_libs_csv hsmc_core)
set(fuzz_libs_preset hsmc_io)
set(fuzz_libs_fuzzygain hsmc_core)
set(fuzz_libs_csvpreset hsmc_io)
set(fuzz_libs_cliopts hsmc_clirequest)
set(fuzz_libs_labcli hsmc_labcommandline hsmc_core)
set(fuzz_libs_session hsmc_io)
set(fuzz_libs_simulate hsmc_io)
foreach(t IN LISTS fuzz_targets)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  add_executable(replay_${t} fuzz_${t}.cpp replay_main.cpp)
  set_target_properties(replay_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  target_link_libraries(replay_${t} PRIVATE ${fuzz_libs_${t}} Qt6::Core)
  hsmc_warnings(replay_${t})
  add_test(NAME fuzz_corpus_${t}
           COMMAND replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  set_tests_properties(fuzz_corpus_${t} PROPERTIES LABELS "fuzz" TIMEOUT 120)
  if(HSMC_BUILD_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs_${t}} Qt6::Core)
  endif()
endforeach()
