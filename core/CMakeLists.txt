# SPDX-License-Identifier: MIT
# hsmc_core: the Qt-free numerics (plants, controllers, fuzzy gain, simulator, metrics, CSV), the
# simulation worker thread and its pacer, and batch runs over many threads.
find_package(Threads REQUIRED)
add_library(hsmc_core STATIC
  model/Types.h model/Format.h model/SinCos.h model/SinCos.cpp
  plants/Plant.h plants/Plant.cpp
  plants/Pendubot.h plants/Pendubot.cpp
  plants/CartDoublePendulum.h plants/CartDoublePendulum.cpp
  plants/CartPole.h plants/CartPole.cpp plants/FurutaPendulum.h plants/FurutaPendulum.cpp
  plants/CartTriplePendulum.h plants/CartTriplePendulum.cpp
  plants/PlantOverrides.h plants/PlantRegistry.h plants/PlantRegistry.cpp
  control/ControllerKind.h control/ControllerKind.cpp
  control/ControllerMemory.h
  control/ControllerParams.h control/ControllerParams.cpp
  control/FuzzyGain.h control/FuzzyGain.cpp
  control/HierarchicalSurfaces.h control/HierarchicalSurfaces.cpp
  control/SlidingModeController.h control/SlidingModeController.cpp control/Hrsmc.h control/Hrfsmc.h
  control/Linearisation.h control/Linearisation.cpp control/Riccati.h control/Riccati.cpp
  control/Lqr.h control/Lqr.cpp control/ConventionalSmc.h control/ConventionalSmc.cpp
  control/SuperTwisting.h control/SuperTwisting.cpp
  sim/SimulationConfig.h sim/Disturbance.h sim/Sample.h
  sim/TruePlant.h sim/TruePlant.cpp
  sim/Simulator.h sim/Simulator.cpp sim/SimulatorTruePlant.cpp sim/ControlledStep.h
  sim/Scenario.h sim/Scenario.cpp sim/RunStatusWord.h sim/RunStatusWord.cpp
  sim/BaselineGains.h sim/BaselineGains.cpp
  sim/PaperCases.h sim/PaperCases.cpp
  sim/Signals.h sim/Signals.cpp
  sim/EventLog.h sim/EventLog.cpp
  sim/EventEdits.h sim/EventEdits.cpp
  sim/KickPulse.h sim/KickPulse.cpp
  sim/RealtimePacer.h sim/RealtimePacer.cpp
  sim/SimulationWorker.h sim/SimulationWorker.cpp sim/WorkerImpl.h sim/WorkerApply.cpp sim/WorkerCommand.h
  metrics/Metrics.h metrics/Metrics.cpp metrics/MetricsAccumulator.h metrics/MetricsAccumulator.cpp
  batch/RunAndMeasure.h batch/RunAndMeasure.cpp
  batch/ControllerComparison.h batch/ControllerComparison.cpp
  batch/Batch.h batch/Batch.cpp
  batch/BatchPath.h batch/BatchPath.cpp
  batch/PackRunner.h batch/PackRunner.cpp
  sim/StopText.h sim/StopText.cpp
  batch/PendubotPack.h batch/PendubotPackKernel.h batch/PendubotPackSse2.cpp batch/PendubotPackAvx2.cpp
  study/StudySpec.h study/StudySpec.cpp study/StudyVariables.cpp
  study/StudyRunner.h study/StudyRunner.cpp
  study/StudyStats.h study/StudyStats.cpp
  io/Csv.h io/Csv.cpp io/CsvWriter.h io/CsvWriter.cpp
  io/ParseList.h io/ParseList.cpp
  io/FuzzySystemModel.h
  io/FuzzyText.h io/FuzzyText.cpp
  io/FuzzyGainExchange.h io/FuzzyGainExchange.cpp
  io/FisFormat.h io/FisFormat.cpp
  io/FllFormat.h io/FllFormat.cpp
  io/FuzzyGainFile.h io/FuzzyGainFile.cpp
)
add_library(hsmc::core ALIAS hsmc_core)
target_include_directories(hsmc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hsmc_core PUBLIC Eigen3::Eigen Boost::headers Threads::Threads)
set_target_properties(hsmc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
hsmc_warnings(hsmc_core)
# The batch kernel (batch/PendubotPackKernel.h): one translation unit per instruction set, chosen at
# run time (batch/BatchPath.cpp), never -march=native. No contraction into FMA anywhere in them: a
# fused multiply-add rounds once where the scalar code rounds twice, and every lane must compute
# what the scalar simulator computes, bit for bit (plants/Pendubot.cpp and model/SinCos.cpp are that
# scalar side).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(batch/PendubotPackSse2.cpp plants/Pendubot.cpp model/SinCos.cpp
                              PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
  set_source_files_properties(batch/PendubotPackAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
endif()
# hsmc_tune: gain optimisation with pagmo2, a library of its own so hsmc_core does not depend on pagmo.
add_subdirectory(tune)
