# SPDX-License-Identifier: MIT
# hsmc_warnings(target): the project's warning set, as a usage requirement of nothing else.
function(hsmc_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                           -Wno-sign-conversion)
    # GCC 12 reports a false -Wrestrict inside libstdc++ for "text" + std::string at -O2
    # (GCC bug 105329, fixed in GCC 13).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-restrict)
    endif()
  endif()
  hsmc_hardening(${target})
endfunction()

# Hardened as Debian builds with hardening=+all: glibc's checked string and memory functions
# (lintian: hardening-no-fortify-functions) and a stack protector, wherever the build optimises
# (_FORTIFY_SOURCE needs -O) and no sanitizer replaces those functions with its own.
function(hsmc_hardening target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT HSMC_SANITIZE)
    target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-U_FORTIFY_SOURCE -D_FORTIFY_SOURCE=2>
                           -fstack-protector-strong)
  endif()
endfunction()
