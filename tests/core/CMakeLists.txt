# SPDX-License-Identifier: MIT
# tests/core: the Qt-free core's QtTest suite, one executable per class under test.
# Every assertion is checked against SPEC.md (closed forms, reference numbers), physics
# (energy conservation, equilibria), control theory (the Lyapunov inequality, the chattering
# amplitude) or values worked by hand in the test's comments — never against pasted output.
set(hsmc_core_tests
  plant                  # plants/Plant: makePlant, plantIds
  pendubot               # plants/Pendubot
  cartdoublependulum     # plants/CartDoublePendulum
  cartpole               # plants/CartPole
  furuta                 # plants/FurutaPendulum
  carttriplependulum     # plants/CartTriplePendulum
  fuzzygain              # control/FuzzyGain
  hierarchicalsurfaces   # control/HierarchicalSurfaces
  controllerparams       # control/ControllerParams (validation, names)
  slidingmodecontroller  # control/SlidingModeController (Hrsmc, Hrfsmc)
  simulator              # sim/Simulator, sim/Disturbance
  runstatusword          # sim/RunStatusWord
  metrics                # metrics/Metrics
  csv                    # io/Csv
  parselist              # io/ParseList
  signals                # sim/Signals
  eventlog               # sim/EventLog
  eventedits             # sim/EventEdits, Simulator::apply, Simulator::run with an event log
  realtimepacer          # sim/RealtimePacer (a fake clock: no waiting)
  controllermemory       # control/ControllerMemory in the simulator state (reset, copy, replay)
  runandmeasure          # batch/RunAndMeasure
  fuzzygainfile          # io/FuzzyGainFile (.fis / .fll export and import)
  trueplant              # sim/TruePlant: model errors, friction, actuator, measurement, delays
  trueplantedits         # Simulator::setTruth and the true plant's edit names: live, replayed, all or nothing
  kick                   # sim/KickPulse: force pulses through M⁻¹, both lanes, refusals, state
  sincos                 # model/SinCos: the Pendubot's sin/cos on both simulation paths
  lqr                    # control/Riccati, control/Linearisation, control/Lqr (closed form, Kleinman)
  baselines              # control/ConventionalSmc, control/SuperTwisting, LQR: closed loop, memory, layer
)
foreach(name IN LISTS hsmc_core_tests)
  hsmc_add_test(${name} SOURCES tst_${name}.cpp CoreTestTypes.h LIBS hsmc_core LABELS core TIMEOUT 120)
endforeach()
hsmc_add_test(properties SOURCES tst_properties.cpp CoreTestTypes.h LIBS hsmc_core LABELS core TIMEOUT 120)
# A plant that falls (leaves its envelope) on both plants; also in the "faults" suite.
hsmc_add_test(falls SOURCES tst_falls.cpp CoreTestTypes.h LIBS hsmc_core LABELS core faults TIMEOUT 120)
# The simulation thread itself: commands, ring, mailbox, recorded edits replayed exactly.
hsmc_add_test(simulationworker SOURCES tst_simulationworker.cpp CoreTestTypes.h LIBS hsmc_core
              LABELS core threads TIMEOUT 300)
