# SPDX-License-Identifier: MIT
# hsmc_report: `hsmc-cli reproduce` and the lab's "Reproduce the paper" — runs the paper's cases,
# renders the figures (offscreen QwtPlot → PNG and SVG), writes the traces and a report that
# judges each claim of the paper (help: figures.md) by stated numeric criteria.
add_library(hsmc_report STATIC
  Claims.h Claims.cpp
  FigureRenderer.h FigureRenderer.cpp
  Reproduce.h Reproduce.cpp
)
add_library(hsmc::report ALIAS hsmc_report)
target_include_directories(hsmc_report PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_report PUBLIC hsmc_core hsmc_io Qt6::Widgets Qwt::Qwt
                                  PRIVATE Qt6::Svg Qt6::Concurrent)
hsmc_warnings(hsmc_report)
