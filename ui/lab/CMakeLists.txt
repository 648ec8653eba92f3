# SPDX-License-Identifier: MIT
# ui/lab — hsmc_ui: the lab window (plots, parameter panel, metrics) on top of the bridge and
# the widgets and the presets (hsmc_io).
add_library(hsmc_ui STATIC
  TraceBuffer.h TraceBuffer.cpp
  TraceSeries.h TraceSeries.cpp
  PlotRows.h PlotRows.cpp
  ZoomLink.h ZoomLink.cpp
  DataCursor.h DataCursor.cpp
  EditLanes.h EditLanes.cpp
  EditMarks.h EditMarks.cpp
  KickControl.h KickControl.cpp
  CanvasAligner.h CanvasAligner.cpp
  ReferenceTrace.h ReferenceTrace.cpp
  PlotPanel.h PlotPanel.cpp PlotPanelStyle.cpp PlotPanelReference.cpp
  ClampingSpinBox.h ClampingSpinBox.cpp
  KeyboardHandBack.h KeyboardHandBack.cpp
  ParameterSlider.h ParameterSlider.cpp
  ParameterPanel.h ParameterPanel.cpp ParameterPanelBadges.cpp
  LanePicker.h LanePicker.cpp
  ParameterSpec.h ParameterSpec.cpp
  TruePlantPanel.h TruePlantPanel.cpp
  RealPlant.h RealPlant.cpp
  MetricsTable.h MetricsTable.cpp
  MetricsReference.cpp
  ReferenceRun.h ReferenceRun.cpp
  RunRecorder.h RunRecorder.cpp
  ImageExportOptions.h ImageExportOptions.cpp
  ImageExportDialog.h ImageExportDialog.cpp
  PlotExport.h PlotExport.cpp
  LabPrompts.h LabPrompts.cpp
  PaperReproduction.h PaperReproduction.cpp
  LabDocument.h LabDocument.cpp LabDocumentText.cpp
  EditRouter.h EditRouter.cpp
  TuningCommand.h TuningCommand.cpp
  LoadCommand.h LoadCommand.cpp
  EditHistory.h EditHistory.cpp
  UprightKeeper.h UprightKeeper.cpp
  StopCauses.h StopCauses.cpp
  PlotOverlayBar.h PlotOverlayBar.cpp
  FailureBanner.h FailureBanner.cpp
  ReplayBar.h ReplayBar.cpp
  RestoreOfferBar.h RestoreOfferBar.cpp
  LabTuning.h LabTuning.cpp
  AppliedParamsFilter.h AppliedParamsFilter.cpp
  LabActions.h LabActions.cpp
  LabToolBar.h LabToolBar.cpp
  LabStatusBar.h LabStatusBar.cpp
  LabExporter.h LabExporter.cpp
  PlotContextMenu.h PlotContextMenu.cpp
  ParameterTuner.h ParameterTuner.cpp
  PresentationMode.h PresentationMode.cpp
  LabWindow.h LabWindow.cpp LabWindowSession.cpp LabWindowTools.cpp
)
set_target_properties(hsmc_ui PROPERTIES AUTOMOC ON)
target_include_directories(hsmc_ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/..")
# Presets, the run's CSV and the session need hsmc_io (always built: ui/io comes before the GUI).
target_link_libraries(hsmc_ui PUBLIC hsmc_core hsmc_bridge hsmc_widgets hsmc_io hsmc_report hsmc_robustness hsmc_tunewindow Qt6::Widgets Qwt::Qwt
                              PRIVATE Qt6::Svg)
hsmc_warnings(hsmc_ui)
