# SPDX-License-Identifier: MIT
# The Qt layer (namespace hsmc::ui / hsmc::io).
add_subdirectory(io)          # hsmc_io: presets (JSON), CSV export; QtCore only, used by the CLI too
if(NOT HSMC_BUILD_GUI)
  return()
endif()
add_subdirectory(widgets)     # hsmc_widgets: plant animation, fuzzy editor, help browser, resources
add_subdirectory(study)       # hsmc_studyplot: a study's map and its figures; hsmc_robustness: the lab's Robustness window
add_subdirectory(tune)        # hsmc_tunewindow: the lab's Tune window (gain tuning on worker threads)
add_subdirectory(bridge)      # hsmc_bridge: Qt signals around core's SimulationWorker
add_subdirectory(lab)         # hsmc_ui: plots, parameter panel, main window
add_subdirectory(report)      # hsmc_report: reproduce the paper (figures, traces, report with verdicts)
