# SPDX-License-Identifier: MIT
# ui/widgets — hsmc_widgets: the plant animation, the fuzzy editor, the help browser and the
# resources they show (help pages, icons). Contract: WidgetsApi.md.
add_library(hsmc_widgets STATIC
  Palette.h
  LaneLabels.h
  PlotStyle.h PlotStyle.cpp
  PlantView.h PlantView.cpp PlantViewLabels.cpp
  KickDrag.h KickDrag.cpp
  FuzzyEditor.h FuzzyEditor.cpp
  FuzzyFileActions.h FuzzyFileActions.cpp
  HelpBrowser.h HelpBrowser.cpp
  ToolTips.h ToolTips.cpp
)
# Both spellings work for users: #include "PlantView.h" and #include "widgets/PlantView.h".
target_include_directories(hsmc_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_widgets PUBLIC hsmc_core Qt6::Widgets Qwt::Qwt PRIVATE hsmc_io)
set_target_properties(hsmc_widgets PROPERTIES AUTOMOC ON)
hsmc_warnings(hsmc_widgets)

# Resources are attached to the target: Qt 6 turns them into object files that travel with the
# static library to whatever links it, so no Q_INIT_RESOURCE is needed in the executables.
set(_res "${PROJECT_SOURCE_DIR}/resources")
set(HSMC_HELP_PAGES index method conventions plants cart-pole furuta-pendulum cart-triple-pendulum parameters real-plant robustness tuning class-demo figures comparison design)
set(_help_files "")
foreach(page IN LISTS HSMC_HELP_PAGES)
  list(APPEND _help_files "${_res}/help/${page}.md")
endforeach()
# The pages' equations: SVGs typeset once by resources/help/make-equations.sh and committed (the
# build needs no TeX). Drawn at run time by Qt's SVG image plugin (libqt6svg6, which the lab
# already links through Qt6::Svg).
file(GLOB _help_equations CONFIGURE_DEPENDS "${_res}/help/equations/*.svg")
list(APPEND _help_files ${_help_equations})
# The plant drawings and default-case dashboards of the plant pages: PNGs made once by
# resources/help/make-plant-figures.sh and committed.
file(GLOB _help_drawings CONFIGURE_DEPENDS "${_res}/help/drawings/*.png")
list(APPEND _help_files ${_help_drawings})
qt_add_resources(hsmc_widgets "help" PREFIX "/help" BASE "${_res}/help" FILES ${_help_files})
qt_add_resources(hsmc_widgets "icons" PREFIX "/icons" BASE "${_res}/icons" FILES
  "${_res}/icons/hsmc-lab.svg"
  "${_res}/icons/run.svg"
  "${_res}/icons/pause.svg"
  "${_res}/icons/step.svg"
  "${_res}/icons/reset.svg"
)
