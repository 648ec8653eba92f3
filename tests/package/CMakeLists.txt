# The .deb is self-contained (issue: packaging). Labelled "package" so it can be left out (-LE package).
add_test(NAME package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package PROPERTIES LABELS "package" TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Desktop integration files pass the freedesktop validators (skipped where they are absent).
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(APPSTREAMCLI appstreamcli)
if(DESKTOP_FILE_VALIDATE)
  add_test(NAME desktop_entry_valid
           COMMAND ${DESKTOP_FILE_VALIDATE} ${CMAKE_SOURCE_DIR}/packaging/desktop/io.github.hsmclab.HsmcLab.desktop)
  set_tests_properties(desktop_entry_valid PROPERTIES LABELS "package")
endif()
if(APPSTREAMCLI)
  add_test(NAME metainfo_valid
           COMMAND ${APPSTREAMCLI} validate --no-net ${CMAKE_SOURCE_DIR}/packaging/desktop/io.github.hsmclab.HsmcLab.metainfo.xml)
  set_tests_properties(metainfo_valid PROPERTIES LABELS "package")
endif()
