# Install layout (GNUInstallDirs) and packages (CPack: .deb and .tar.gz).
#
# Debian 12 has no Qt 6 Qwt package, so a Qwt that is not the system's (the one bootstrap.sh
# builds) is shipped privately in lib/hsmc-lab/ and found through the executables' RPATH;
# the .deb's other dependencies are computed by dpkg-shlibdeps.
include(GNUInstallDirs)

set(HSMC_APP_ID io.github.hsmclab.HsmcLab)
set(HSMC_PRIVATE_LIBDIR "${CMAKE_INSTALL_LIBDIR}/hsmc-lab")

set(_hsmc_executables hsmc-cli)
if(TARGET hsmc-lab)
  list(APPEND _hsmc_executables hsmc-lab)
endif()
set_target_properties(${_hsmc_executables} PROPERTIES INSTALL_RPATH "$ORIGIN/../${HSMC_PRIVATE_LIBDIR}")
install(TARGETS ${_hsmc_executables} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TARGET Qwt::Qwt AND Qwt_LIBRARY AND NOT Qwt_LIBRARY MATCHES "^/usr/")
  get_filename_component(_qwt_dir "${Qwt_LIBRARY}" DIRECTORY)
  file(GLOB _qwt_files "${_qwt_dir}/libqwt*.so*")
  install(FILES ${_qwt_files} DESTINATION ${HSMC_PRIVATE_LIBDIR})
endif()

set(_src "${CMAKE_SOURCE_DIR}")
install(FILES "${_src}/packaging/desktop/${HSMC_APP_ID}.desktop" DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES "${_src}/packaging/desktop/${HSMC_APP_ID}.metainfo.xml" DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
if(EXISTS "${_src}/resources/icons/hsmc-lab.svg")
  install(FILES "${_src}/resources/icons/hsmc-lab.svg" DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(DIRECTORY "${_src}/resources/presets/" DESTINATION ${CMAKE_INSTALL_DATADIR}/hsmc-lab/presets
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md")
if(EXISTS "${_src}/resources/help")
  # The pages and their typeset equations; the LaTeX sources and the script stay in the repository.
  install(DIRECTORY "${_src}/resources/help/" DESTINATION ${CMAKE_INSTALL_DATADIR}/hsmc-lab/help
          FILES_MATCHING PATTERN "*.md" PATTERN "*.svg")
endif()
install(FILES "${_src}/packaging/man/hsmc-cli.1" "${_src}/packaging/man/hsmc-lab.1"
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(CPACK_PACKAGE_NAME hsmc-lab)
set(CPACK_PACKAGE_VENDOR "HSMC Lab developers")
set(CPACK_PACKAGE_CONTACT "HSMC Lab developers <hsmc-lab@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Interactive laboratory for hierarchical sliding mode control")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps must know that libqwt comes with the package itself, not from a Debian package.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/_CPack_Packages/Linux/DEB/${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-Linux/usr/${HSMC_PRIVATE_LIBDIR}")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "HSMC Lab runs the Pendubot or the cart double inverted pendulum under
 hierarchical robust sliding mode control (HRSMC) and its fuzzy variant (HRFSMC)
 side by side, with live plots, animation and sliders for every gain.")
set(CPACK_ARCHIVE_FILE_NAME "${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-Linux")
include(CPack)
