# SPDX-License-Identifier: MIT
# The .deb is self-contained and lintian-clean (issues: packaging, licence). Labelled "package" so
# it can be left out (-LE package).
add_test(NAME package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR}
                              ${PROJECT_VERSION} ${CMAKE_SOURCE_DIR})
set_tests_properties(package PROPERTIES LABELS "package" TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# One version: CHANGELOG.md's top release, the Debian changelog and the AppStream release are the
# CMake project version (HsmcRelease.cmake makes the latter two from the first).
add_test(NAME release_version
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_release.sh ${PROJECT_VERSION} ${HSMC_RELEASE_DIR}
                 ${CMAKE_SOURCE_DIR}/packaging/CHANGELOG.md)
set_tests_properties(release_version PROPERTIES LABELS "package")

# Desktop integration files pass the freedesktop validators (bootstrap.sh installs both; a build
# configured by hand without them says so and fails).
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(APPSTREAMCLI appstreamcli)
foreach(_tool DESKTOP_FILE_VALIDATE APPSTREAMCLI)
  if(NOT ${_tool})
    set(${_tool} ${CMAKE_COMMAND} -E false "${_tool}-not-found")
  endif()
endforeach()
add_test(NAME desktop_entry_valid
         COMMAND ${DESKTOP_FILE_VALIDATE} ${CMAKE_SOURCE_DIR}/packaging/desktop/io.github.hsmclab.HsmcLab.desktop)
set_tests_properties(desktop_entry_valid PROPERTIES LABELS "package")
add_test(NAME metainfo_valid
         COMMAND ${APPSTREAMCLI} validate --no-net --explain ${HSMC_RELEASE_DIR}/${HSMC_APP_ID}.metainfo.xml)
set_tests_properties(metainfo_valid PROPERTIES LABELS "package")
