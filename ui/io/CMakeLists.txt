# SPDX-License-Identifier: MIT
# hsmc_io: presets (JSON), trace export (CSV), safe file writing and bounded reading.
# QtCore only: the headless CLI links it.
add_library(hsmc_io STATIC
  StudyFile.h StudyFile.cpp StudyRunsCsv.h StudyRunsCsv.cpp
  Preset.h Preset.cpp
  PresetDocument.h
  PresetSchema.h PresetSchema.cpp
  PresetWriter.h PresetWriter.cpp
  LaneReader.h LaneReader.cpp
  CoreVerdict.h
  JsonFieldReader.h JsonFieldReader.cpp
  StrictJson.h StrictJson.cpp
  JsonWriter.h JsonWriter.cpp
  BuiltinPresets.h BuiltinPresets.cpp
  QtText.h SafeFile.h SafeFile.cpp
  BoundedReader.h BoundedReader.cpp
  RunBudget.h RunBudget.cpp
  SessionSettings.h SessionSettings.cpp
  TraceExport.h TraceExport.cpp TraceCsvWriter.h TraceCsvWriter.cpp
  FuzzyGainFiles.h FuzzyGainFiles.cpp
)
add_library(hsmc::io ALIAS hsmc_io)
# Both spellings work: #include "io/Preset.h" (from ui/) and #include "Preset.h".
target_include_directories(hsmc_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/ui)
target_link_libraries(hsmc_io PUBLIC hsmc_core Qt6::Core)
hsmc_warnings(hsmc_io)

# The built-in presets, compiled in so ":/presets/<name>.json" works in the CLI and the GUI.
# A static library's resources need their initialiser linked in: qt_add_resources on a target
# makes an object library that CMake propagates to whoever links hsmc_io.
qt_add_resources(hsmc_io "presets"
  PREFIX "/presets"
  BASE ${CMAKE_SOURCE_DIR}/resources/presets
  FILES
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-paper-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-paper-k1-5.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-paper-like-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-paper-like-k1-5.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-paper-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-paper-k1-5.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-paper-like-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-paper-like-k1-5.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-realistic-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-realistic-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-pole-default.json
    ${CMAKE_SOURCE_DIR}/resources/presets/furuta-pendulum-default.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-triple-pendulum-default-k1-0.01.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-lqr.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-smc.json
    ${CMAKE_SOURCE_DIR}/resources/presets/pendubot-super-twisting.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-lqr.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-smc.json
    ${CMAKE_SOURCE_DIR}/resources/presets/cart-double-pendulum-super-twisting.json
)

# The example studies (resources/studies/README.md: the schema), ":/studies/<name>.json".
qt_add_resources(hsmc_io "studies"
  PREFIX "/studies"
  BASE ${CMAKE_SOURCE_DIR}/resources/studies
  FILES
    ${CMAKE_SOURCE_DIR}/resources/studies/pendubot-map-16x16.json
    ${CMAKE_SOURCE_DIR}/resources/studies/pendubot-roa-32x32.json
    ${CMAKE_SOURCE_DIR}/resources/studies/pendubot-model-errors-mc.json
    ${CMAKE_SOURCE_DIR}/resources/studies/cart-double-pendulum-map-16x16.json
)
