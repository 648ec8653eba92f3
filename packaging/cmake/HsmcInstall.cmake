# SPDX-License-Identifier: MIT
# Install layout (GNUInstallDirs) and packages (CPack: .deb and .tar.gz).
#
# Debian 12 has no Qt 6 Qwt package, so a Qwt that is not the system's (the one bootstrap.sh
# builds) is shipped privately in lib/hsmc-lab/qwt/ and found through the executables' RPATH;
# the .deb's other dependencies are computed by dpkg-shlibdeps. It sits one folder below
# lib/hsmc-lab because CPack adds ldconfig calls to the maintainer scripts for any shared object
# in a folder whose parent is /usr/lib, and a private library must not be in ld.so's cache
# (lintian: maintscript-calls-ldconfig).
#
# Debian policy wants, and lintian (tests/package/test_package.sh) checks: a machine-readable
# copyright file naming every bundled component with its own licence, the changelog and the
# manual pages compressed with gzip -9n, a description within policy. What lintian may still
# say, and why, is in packaging/deb/lintian-overrides (shipped where lintian reads it).
include(GNUInstallDirs)

set(HSMC_PRIVATE_LIBDIR "${CMAKE_INSTALL_LIBDIR}/hsmc-lab/qwt")
set(HSMC_HOMEPAGE "https://github.com/hsmclab/hsmc-lab")
set(HSMC_DOCDIR "${CMAKE_INSTALL_DATADIR}/doc/hsmc-lab")

set(_hsmc_executables hsmc-cli)
if(TARGET hsmc-lab)
  list(APPEND _hsmc_executables hsmc-lab)
endif()
set_target_properties(${_hsmc_executables} PROPERTIES INSTALL_RPATH "$ORIGIN/../${HSMC_PRIVATE_LIBDIR}")
install(TARGETS ${_hsmc_executables} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Hardened as Debian builds with hardening=+all: the dynamic relocations resolved at start and the
# GOT read-only after (lintian: hardening-no-bindnow).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  foreach(_exe IN LISTS _hsmc_executables)
    target_link_options(${_exe} PRIVATE "LINKER:-z,relro,-z,now")
  endforeach()
endif()

# The bundled Qwt and its licence. bootstrap.sh keeps Qwt's COPYING in the prefix it builds
# into; with another QWT_ROOT, point HSMC_QWT_LICENSE at the COPYING of that Qwt's source.
set(HSMC_COPYRIGHT_BUNDLED_FILES "")
set(HSMC_COPYRIGHT_BUNDLED_LICENSES "")
if(TARGET Qwt::Qwt AND Qwt_LIBRARY AND NOT Qwt_LIBRARY MATCHES "^/usr/")
  get_filename_component(_qwt_dir "${Qwt_LIBRARY}" DIRECTORY)
  file(GLOB _qwt_files "${_qwt_dir}/libqwt*.so.*")  # the runtime names, not the link-time libqwt.so
  install(FILES ${_qwt_files} DESTINATION ${HSMC_PRIVATE_LIBDIR})
  find_file(HSMC_QWT_LICENSE NAMES COPYING
            HINTS "${_qwt_dir}/.." "${_qwt_dir}/../share/doc/qwt" NO_DEFAULT_PATH
            DOC "Qwt's licence (COPYING from its source tree), quoted in the package's copyright file")
  if(HSMC_QWT_LICENSE)
    file(READ "${HSMC_QWT_LICENSE}" _qwt_license)
    # DEP-5 form: each line indented by one space, an empty line as " .", no trailing blanks.
    string(REPLACE "\r" "" _qwt_license "${_qwt_license}")
    string(REPLACE "\t" "        " _qwt_license "${_qwt_license}")
    string(REGEX REPLACE "[ ]+\n" "\n" _qwt_license "${_qwt_license}")
    string(REGEX REPLACE "^\n+" "" _qwt_license "${_qwt_license}")
    string(REGEX REPLACE "\n+$" "" _qwt_license "${_qwt_license}")
    string(REGEX REPLACE "\n\n\n+" "\n\n" _qwt_license "${_qwt_license}")
    string(REPLACE "\n\n" "\n.\n" _qwt_license "${_qwt_license}")
    string(REPLACE "\n" "\n " _qwt_license "${_qwt_license}")
    set(HSMC_COPYRIGHT_BUNDLED_FILES
        "\nFiles: usr/${HSMC_PRIVATE_LIBDIR}/*
Copyright: 1997 Josef Wilgen
           2002, 2008 Uwe Rathmann
License: Qwt-1.0
Comment: Qwt ${Qwt_VERSION}, the plotting library, built for Qt 6 from Debian's
 qwt source package (Debian 12 has no Qt 6 build of it) and shipped with
 HSMC Lab for its own use only. The Qwt License 1.0 below is Qwt's COPYING:
 the GNU LGPL 2.1 with exceptions. On Debian systems the LGPL 2.1 alone is
 also in \"/usr/share/common-licenses/LGPL-2.1\".
 .
 HSMC Lab is based in part on the work of the Qwt project.
")
    set(HSMC_COPYRIGHT_BUNDLED_LICENSES "\nLicense: Qwt-1.0\n ${_qwt_license}\n")
  else()
    message(WARNING "HsmcInstall: no licence found for the bundled Qwt (${_qwt_dir}); "
                    "'cmake --install' and the package will refuse to ship it. Run "
                    "./packaging/bootstrap.sh build, or set HSMC_QWT_LICENSE to Qwt's COPYING.")
    install(CODE "message(FATAL_ERROR \"the bundled Qwt has no licence: set HSMC_QWT_LICENSE to Qwt's COPYING\")")
  endif()
endif()
configure_file("${CMAKE_SOURCE_DIR}/packaging/deb/copyright.in" "${HSMC_RELEASE_DIR}/copyright" @ONLY)

# The changelog and the manual pages (their version and date from the release), compressed as
# Debian wants them (-n: no name, no time stamp, so the same sources give the same bytes).
find_program(GZIP_EXECUTABLE gzip REQUIRED)
set(_src "${CMAKE_SOURCE_DIR}")
foreach(_page hsmc-cli.1 hsmc-lab.1)
  configure_file("${_src}/packaging/man/${_page}.in" "${HSMC_RELEASE_DIR}/man/${_page}" @ONLY)
endforeach()
set(_gz_outputs "")
foreach(_doc IN ITEMS "${HSMC_RELEASE_DIR}/changelog" "${HSMC_RELEASE_DIR}/man/hsmc-cli.1"
                      "${HSMC_RELEASE_DIR}/man/hsmc-lab.1")
  get_filename_component(_name "${_doc}" NAME)
  set(_out "${HSMC_RELEASE_DIR}/gz/${_name}")
  add_custom_command(OUTPUT "${_out}.gz"
                     COMMAND ${CMAKE_COMMAND} -E make_directory "${HSMC_RELEASE_DIR}/gz"
                     COMMAND ${CMAKE_COMMAND} -E copy "${_doc}" "${_out}"
                     COMMAND ${GZIP_EXECUTABLE} -9nf "${_out}"
                     DEPENDS "${_doc}"
                     COMMENT "Compressing ${_name}" VERBATIM)
  list(APPEND _gz_outputs "${_out}.gz")
endforeach()
add_custom_target(hsmc_docs ALL DEPENDS ${_gz_outputs})
install(FILES "${HSMC_RELEASE_DIR}/gz/changelog.gz" "${HSMC_RELEASE_DIR}/copyright" DESTINATION ${HSMC_DOCDIR})
install(FILES "${HSMC_RELEASE_DIR}/gz/hsmc-cli.1.gz" "${HSMC_RELEASE_DIR}/gz/hsmc-lab.1.gz"
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# lintian reads a package's overrides from the package itself; those for the bundled Qwt only
# when it is bundled (an override that silences nothing is a lintian tag of its own).
file(READ "${_src}/packaging/deb/lintian-overrides" _overrides)
if(HSMC_COPYRIGHT_BUNDLED_FILES)
  file(READ "${_src}/packaging/deb/lintian-overrides.qwt" _qwt_overrides)
  string(APPEND _overrides "\n${_qwt_overrides}")
endif()
hsmc_write_if_changed("${HSMC_RELEASE_DIR}/lintian-overrides" "${_overrides}")
set_property(DIRECTORY "${CMAKE_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${_src}/packaging/deb/lintian-overrides" "${_src}/packaging/deb/lintian-overrides.qwt")
install(FILES "${HSMC_RELEASE_DIR}/lintian-overrides" DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
        RENAME hsmc-lab)

install(FILES "${_src}/packaging/desktop/${HSMC_APP_ID}.desktop" DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES "${HSMC_RELEASE_DIR}/${HSMC_APP_ID}.metainfo.xml" DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
if(EXISTS "${_src}/resources/icons/hsmc-lab.svg")
  install(FILES "${_src}/resources/icons/hsmc-lab.svg" DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
# The presets are data (a user opens them); the help pages (compiled in, and copied here for
# reading outside the lab) and the preset format are documentation, so they go with the docs.
install(DIRECTORY "${_src}/resources/presets/" DESTINATION ${CMAKE_INSTALL_DATADIR}/hsmc-lab/presets
        FILES_MATCHING PATTERN "*.json")
install(FILES "${_src}/resources/presets/README.md" DESTINATION ${HSMC_DOCDIR} RENAME presets.md)
if(EXISTS "${_src}/resources/help")
  # The pages, their typeset equations and plant figures; the LaTeX sources and the scripts stay in
  # the repository.
  install(DIRECTORY "${_src}/resources/help/" DESTINATION ${HSMC_DOCDIR}/help
          FILES_MATCHING PATTERN "*.md" PATTERN "*.svg" PATTERN "*.png")
endif()

set(CPACK_PACKAGE_NAME hsmc-lab)
set(CPACK_PACKAGE_VENDOR "HSMC Lab developers")
set(CPACK_PACKAGE_CONTACT "${HSMC_MAINTAINER}")
set(CPACK_PACKAGE_HOMEPAGE_URL "${HSMC_HOMEPAGE}")
# Policy 3.4.1: the synopsis is a phrase under 80 characters, not repeating the package name.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive laboratory for hierarchical sliding mode control")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_HSMC_STRIP "${CMAKE_STRIP}")
set(CPACK_PRE_BUILD_SCRIPTS "${CMAKE_CURRENT_LIST_DIR}/HsmcStripPackage.cmake")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps must know that libqwt comes with the package itself, not from a Debian package.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/_CPack_Packages/Linux/DEB/${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-Linux/usr/${HSMC_PRIVATE_LIBDIR}")
# CPack indents each line by one space; lintian wants none over 80 characters.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "HSMC Lab runs the Pendubot or the cart double inverted pendulum under
hierarchical robust sliding mode control (HRSMC) and its fuzzy variant
(HRFSMC) side by side, on two copies of the plant with the same
disturbance. Live plots show the angles, the control effort and the sliding
surfaces, with an animation of each plant; every gain and the fuzzy
membership functions can be changed while the run goes on.

Runs can be saved as presets and exported as CSV traces and as PNG, SVG or
PDF figures. The command-line tool hsmc-cli runs the same simulations
headless and redraws the figures of the method's paper with a verdict on
each of its claims.")
set(CPACK_ARCHIVE_FILE_NAME "${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-Linux")
include(CPack)
