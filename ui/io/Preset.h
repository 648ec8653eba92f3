// SPDX-License-Identifier: MIT
#pragma once
// Presets: a run's full description (core::Scenario, its event log, a name and a description)
// as a JSON file (schema in resources/presets/README.md, owned by PresetSchema.h). Loading
// validates everything and names the offending field; a refused preset changes nothing. Saving
// goes through SafeFile (the old file survives any failure).
//
// The pieces: StrictJson (what Qt's parser lets through), JsonFieldReader and LaneReader
// (typed fields), PresetSchema (versions and migrations), PresetWriter (the text),
// BuiltinPresets (the compiled-in files), BoundedReader and SafeFile (files).
#include "BuiltinPresets.h"
#include "PresetDocument.h"
#include "PresetSchema.h"
#include "SafeFile.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <string_view>

namespace hsmc::io {

/// The largest preset file read (a preset is a few kB; this keeps a mistaken "open" of a big
/// file, or of /dev/zero, from reading it into memory).
inline constexpr qint64 kMaxPresetBytes = 1 << 20;

/// Parses and validates preset JSON (any schema version this build reads).
[[nodiscard]] PresetResult presetFromJson(const QByteArray& json);
/// Reads a preset file (a path or a ":/presets/…" resource), bounded (BoundedReader).
[[nodiscard]] PresetResult loadPreset(const QString& path);

/// The JSON text of s (indented, stable key order, current schema, no events).
[[nodiscard]] QByteArray presetToJson(const core::Scenario& s);
/// presetToJson with a name and a description (empty strings are left out of the file).
[[nodiscard]] QByteArray presetToJson(const core::Scenario& s, const PresetInfo& info);
/// The JSON text of a whole preset, events included.
[[nodiscard]] QByteArray presetToJson(const PresetDocument& doc);

/// Writes s to path; on failure returns false, sets *error (it says the file was NOT saved) and
/// leaves the old file. A scenario core::validate refuses is not written.
bool savePreset(const QString& path, const core::Scenario& s, QString* error = nullptr);
bool savePreset(const QString& path, const core::Scenario& s, const PresetInfo& info, QString* error = nullptr);
bool savePreset(const QString& path, const PresetDocument& doc, QString* error = nullptr);

/// The built-in presets (resource paths ":/presets/….json"), default first.
[[nodiscard]] QStringList builtInPresets();
/// The default preset's resource path (the paper's Pendubot, k1 = 0.01).
[[nodiscard]] QString defaultPresetPath();
/// The default built-in preset of a plant, by the plant id the preset declares; empty if none.
[[nodiscard]] QString defaultPresetFor(std::string_view plantId);

/// The name and description of preset JSON; empty strings when absent or unreadable (a menu
/// can always show something: fall back to the file name).
[[nodiscard]] PresetInfo presetInfo(const QByteArray& json);
[[nodiscard]] PresetInfo presetInfoFromFile(const QString& path);

}  // namespace hsmc::io
