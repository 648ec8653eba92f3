# SPDX-License-Identifier: MIT
# HSMC_SANITIZE=address -> ASan + UBSan; HSMC_SANITIZE=thread -> TSan. Applied to every target.
if(HSMC_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(HSMC_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT HSMC_SANITIZE STREQUAL "")
  message(FATAL_ERROR "HSMC_SANITIZE must be empty, 'address' or 'thread' (got '${HSMC_SANITIZE}')")
endif()

# Fuzz builds: coverage instrumentation on all of our code, so libFuzzer sees inside the core and
# the preset loader, not only the fuzz entry points (which add -fsanitize=fuzzer to link).
if(HSMC_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
