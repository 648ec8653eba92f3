# SPDX-License-Identifier: MIT
# hsmc_report: `hsmc-cli reproduce` and the lab's "Reproduce the paper" — runs the paper's cases
# (CaseRun, off the GUI thread), writes their traces (TraceWriter), renders the figures
# (PaperFigures → FigureRenderer: offscreen QwtPlot → PNG and SVG) and the report
# (ReproductionReport → ReportDocument → Markdown and HTML) that judges each claim (Claims) by
# stated numeric criteria. ReproductionRunner drives it; ReproductionDialog is the lab's front.
add_library(hsmc_report STATIC
  CaseRun.h CaseRun.cpp
  ClaimJudgement.h ClaimJudgement.cpp
  ComparisonReport.h ComparisonReport.cpp
  Claims.h Claims.cpp ClaimTable.cpp
  FigureRenderer.h FigureRenderer.cpp
  PaperFigures.h PaperFigures.cpp
  ReportDocument.h ReportDocument.cpp
  ReproduceOptions.h ReproduceOptions.cpp
  ReproductionDialog.h ReproductionDialog.cpp
  ReproductionPlan.h ReproductionPlan.cpp
  ReproductionReport.h ReproductionReport.cpp
  ReproductionResult.h
  ReproductionRunner.h ReproductionRunner.cpp
  TraceWriter.h TraceWriter.cpp
)
add_library(hsmc::report ALIAS hsmc_report)
target_include_directories(hsmc_report PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(hsmc_report PUBLIC hsmc_core hsmc_io Qt6::Widgets Qwt::Qwt
                                  PRIVATE hsmc_widgets Qt6::Svg)
set_target_properties(hsmc_report PROPERTIES AUTOMOC ON)
hsmc_warnings(hsmc_report)
