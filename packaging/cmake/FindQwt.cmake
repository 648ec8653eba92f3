# SPDX-License-Identifier: MIT
# FindQwt: locates a Qt 6 build of Qwt and defines the imported target Qwt::Qwt.
#
# Qwt ships no CMake package. Searched, in order: QWT_ROOT (CMake variable or environment),
# the names distributions give a Qt 6 build (libqwt-qt6, Homebrew's qwt framework), then the
# prefix packaging/bootstrap.sh builds into (~/.cache/hsmc-lab/qwt-6.3.0-qt6-r2: keep the name in
# step with bootstrap.sh's qwt_recipe).
# Result variables: Qwt_FOUND, Qwt_VERSION, Qwt_INCLUDE_DIR, Qwt_LIBRARY.
include(FindPackageHandleStandardArgs)

set(_qwt_cache "$ENV{XDG_CACHE_HOME}")
if(NOT _qwt_cache)
  set(_qwt_cache "$ENV{HOME}/.cache")
endif()
set(_qwt_hints ${QWT_ROOT} $ENV{QWT_ROOT})
set(_qwt_fallback "${_qwt_cache}/hsmc-lab/qwt-6.3.0-qt6-r2")

# A Qwt found earlier outside the QWT_ROOT given now (bootstrap.sh moved to a new Qwt build) is
# searched for again, instead of the old one being kept from the cache.
if(_qwt_hints AND Qwt_LIBRARY)
  set(_qwt_under_hint FALSE)
  foreach(_hint IN LISTS _qwt_hints)
    file(REAL_PATH "${_hint}" _hint_real)
    file(REAL_PATH "${Qwt_LIBRARY}" _lib_real)
    string(FIND "${_lib_real}" "${_hint_real}/" _at)
    if(_at EQUAL 0)
      set(_qwt_under_hint TRUE)
    endif()
  endforeach()
  if(NOT _qwt_under_hint)
    message(STATUS "FindQwt: ${Qwt_LIBRARY} is not under QWT_ROOT (${_qwt_hints}): searching again")
    unset(Qwt_INCLUDE_DIR CACHE)
    unset(Qwt_LIBRARY CACHE)
    unset(HSMC_QWT_LICENSE CACHE)
  endif()
endif()

find_path(Qwt_INCLUDE_DIR NAMES qwt_plot.h
  HINTS ${_qwt_hints}
  PATH_SUFFIXES include include/qwt-qt6 include/qwt6-qt6 qwt-qt6 lib/qwt.framework/Headers
  PATHS /usr/include /usr/local/include /opt/homebrew ${_qwt_fallback}
  NO_CMAKE_SYSTEM_PATH)
find_library(Qwt_LIBRARY NAMES qwt-qt6 qwt6-qt6 qwt
  HINTS ${_qwt_hints}
  PATH_SUFFIXES lib lib64
  PATHS /usr/lib /usr/local/lib /opt/homebrew/lib ${_qwt_fallback}
  NO_CMAKE_SYSTEM_PATH)

# Debian's /usr/include/qwt and libqwt.so are the Qt 5 build: refuse a library linked to Qt 5.
if(Qwt_LIBRARY AND Qwt_LIBRARY MATCHES "^/usr/lib" AND NOT Qwt_LIBRARY MATCHES "qt6")
  message(STATUS "FindQwt: ignoring ${Qwt_LIBRARY} (not a Qt 6 build)")
  unset(Qwt_LIBRARY CACHE)
  unset(Qwt_INCLUDE_DIR CACHE)
endif()

if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_ver REGEX "define QWT_VERSION_STR")
  string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" Qwt_VERSION "${_qwt_ver}")
endif()

find_package_handle_standard_args(Qwt
  REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION
  REASON_FAILURE_MESSAGE "run ./packaging/bootstrap.sh build, or set QWT_ROOT to a Qt 6 Qwt prefix")

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  add_library(Qwt::Qwt UNKNOWN IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "Qt6::Widgets;Qt6::Svg;Qt6::PrintSupport;Qt6::Concurrent")
  # Qwt's qmake build defines QWT_DLL for shared libraries; harmless on Linux, needed on Windows.
  if(Qwt_LIBRARY MATCHES "\\.(so|dylib)")
    set_property(TARGET Qwt::Qwt APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS QWT_DLL)
  endif()
endif()
mark_as_advanced(Qwt_INCLUDE_DIR Qwt_LIBRARY)
