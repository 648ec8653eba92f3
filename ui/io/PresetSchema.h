// SPDX-License-Identifier: MIT
#pragma once
// PresetSchema: the one owner of the preset schema (fields in resources/presets/README.md) —
// the version written, the version plan, and the migrations that read older files.
//
// Version plan. Every version stays readable: an older file is read through a migration, tested
// from a committed file of that version (tests/io/data/), and saving writes the current one.
//   1  "plant", "x0", "duration", one object per controller ("hrsmc", "hrfsmc"), "simulation".
//      Migration: "hrsmc" and "hrfsmc" become lanes 0 and 1 (HRSMC | HRFSMC), no events.
//   2  (written by this build) "lanes": [{"controller": "<id>", …its parameters}, …], one to
//      core::kMaxLanes controllers side by side; "events": the event log as text lines
//      (core/sim/EventLog.h: "@<k> edit lanes=<mask> <name>=<value> …"), [] for a run that
//      changes nothing.
//   2, optional additions, so that every file written before them stays a valid v2:
//      "true_plant" (read and written by this build: the plant the run integrates when it differs
//      from the model the controllers assume, core/sim/TruePlant.h; written only when it does, so
//      an ideal scenario's file keeps its bytes; every field inside optional, off when absent).
//      "plots" (read and written by this build: the signals of each plot row, as arrays of ids of
//      core/sim/Signals.h, [["x1"], ["u", "u_eq"]]; written only when they are not the lab's
//      default rows; an unknown id is refused by name). A reader that predates an addition
//      refuses it by name, saying a newer HSMC Lab is needed, rather than guessing ("signals" is
//      such a name: reserved, refused).
//   Studies are files of their own that reference presets by path and schema version; a preset
//   never embeds a study.
// A change an old reader would misread (a new required field, a changed meaning) raises the
// version; a reader refuses files newer than itself.
//
// Limits: the reader checks JSON types; which values are allowed comes from the core's
// validation (core::validate), asked field by field so the message names the field.
#include "PresetDocument.h"

#include <QJsonObject>

#include <cstdint>

namespace hsmc::io {

/// The schema version this build writes (and the newest it reads).
inline constexpr int kPresetSchemaVersion = 2;

/// Seeds are 64-bit but JSON numbers are doubles: integers above 2^53 are not exact in them.
/// A preset stores a seed ≤ 2^53 as a number and a larger one as a decimal string.
inline constexpr std::uint64_t kLargestJsonExactInteger = std::uint64_t{1} << 53;

class PresetSchema {
public:
    /// Reads the top-level object of a preset of any version this build knows, migrating older
    /// ones (PresetResult::note then says so). Never throws: a refusal is in PresetResult::error.
    [[nodiscard]] static PresetResult read(const QJsonObject& root);
};

}  // namespace hsmc::io
