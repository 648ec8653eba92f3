# SPDX-License-Identifier: MIT
# Habits CI enforces on the files git tracks: every source file starts with its SPDX licence line,
# every C++ file is as Debian 12's clang-format-14 formats it with the repository's .clang-format.
# Both skip (exit 77) outside a git checkout, e.g. in a source tarball: there is no list of
# tracked files there, and the tarball was checked before it was made.
foreach(check spdx_headers clang_format)
  add_test(NAME ${check} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.sh ${CMAKE_SOURCE_DIR})
endforeach()
set_tests_properties(spdx_headers clang_format PROPERTIES LABELS style SKIP_RETURN_CODE 77 TIMEOUT 300)
