# The GUI layer (namespace hsmc::ui): widgets, plots, and the bridge to the simulation thread.
if(NOT HSMC_BUILD_GUI)
  return()
endif()
