# SPDX-License-Identifier: MIT
# HSMC_SANITIZE=address -> ASan + UBSan; HSMC_SANITIZE=thread -> TSan. Applied to every target.
if(HSMC_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen switches to its own aligned allocator when it sees __SANITIZE_ADDRESS__, but libpagmo
  # (built without the sanitizer) allocates its Eigen members with plain malloc: a pagmo::cmaes
  # built there and destroyed in our code was freed by the wrong allocator (ASan reported a heap
  # overflow in handmade_aligned_free). glibc's and ASan's malloc both return 16-byte-aligned
  # blocks on x86-64, which is all Eigen needs here, so every translation unit uses plain malloc.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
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
