#pragma once
// Presets: a run's full description (core::Scenario) as a JSON file (schema in
// resources/presets/README.md). Loading validates everything and names the offending field;
// a refused preset changes nothing. Saving goes through QSaveFile.
#include "sim/Scenario.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>

namespace hsmc::io {

inline constexpr int kPresetSchemaVersion = 1;

struct PresetResult {
    std::optional<core::Scenario> scenario;  ///< set on success
    QString error;                           ///< set on failure: names the field and the problem
    [[nodiscard]] bool ok() const { return scenario.has_value(); }
};

/// Parses and validates preset JSON.
[[nodiscard]] PresetResult presetFromJson(const QByteArray& json);
/// Reads a preset file (a path or a ":/presets/…" resource).
[[nodiscard]] PresetResult loadPreset(const QString& path);
/// The JSON text of s (indented, stable key order).
[[nodiscard]] QByteArray presetToJson(const core::Scenario& s);
/// Writes s to path through QSaveFile; on failure returns false, sets *error, leaves the old file.
bool savePreset(const QString& path, const core::Scenario& s, QString* error = nullptr);
/// The built-in presets (resource paths ":/presets/….json"), default first.
[[nodiscard]] QStringList builtInPresets();
/// The default preset's resource path (the paper's Pendubot, k1 = 0.01).
[[nodiscard]] QString defaultPresetPath();

}  // namespace hsmc::io
