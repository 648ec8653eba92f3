# SPDX-License-Identifier: MIT
# CPack pre-build script (CPACK_PRE_BUILD_SCRIPTS, HsmcInstall.cmake): after the install into the
# staging folder, before the package is made, strip each ELF file as Debian's dh_strip does. CPack's
# own stripping keeps the .comment and .note sections (lintian: binary-has-unneeded-section);
# shared libraries lose their unneeded symbols too.
if(NOT CPACK_HSMC_STRIP)
  return()
endif()
file(GLOB_RECURSE _files LIST_DIRECTORIES false "${CPACK_TEMPORARY_INSTALL_DIRECTORY}/*")
foreach(_f IN LISTS _files)
  if(IS_SYMLINK "${_f}")
    continue()
  endif()
  file(READ "${_f}" _magic LIMIT 4 HEX)
  if(NOT _magic STREQUAL "7f454c46")  # "\x7fELF"
    continue()
  endif()
  set(_args --remove-section=.comment --remove-section=.note)
  if(_f MATCHES "\\.so(\\.[0-9]+)*$")
    list(APPEND _args --strip-unneeded)
  endif()
  execute_process(COMMAND "${CPACK_HSMC_STRIP}" ${_args} "${_f}" RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "strip ${_f}: ${_err}")
  endif()
endforeach()
