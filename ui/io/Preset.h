#pragma once
// Presets: a run's full description (core::Scenario) as a JSON file (schema in
// resources/presets/README.md). Loading validates everything and names the offending field;
// a refused preset changes nothing. Saving goes through SafeFile (the old file survives any
// failure); reading through BoundedReader (no input can grow memory or block).
#include "SafeFile.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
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

// ---- additions beyond the interface above ------------------------------------------------

/// The optional words for people a preset carries ("name", "description"); not part of the run.
struct PresetInfo {
    QString name;
    QString description;
};
/// presetToJson with a name and a description (empty strings are left out of the file).
[[nodiscard]] QByteArray presetToJson(const core::Scenario& s, const PresetInfo& info);
/// savePreset with a name and a description.
bool savePreset(const QString& path, const core::Scenario& s, const PresetInfo& info, QString* error = nullptr);
/// The name and description of preset JSON; empty strings when absent or unreadable (a menu
/// can always show something: fall back to the file name).
[[nodiscard]] PresetInfo presetInfo(const QByteArray& json);
[[nodiscard]] PresetInfo presetInfoFromFile(const QString& path);

/// Seeds are 64-bit but JSON numbers are doubles: integers above 2^53 are not exact in them.
/// A preset stores a seed ≤ 2^53 as a number and a larger one as a decimal string.
inline constexpr std::uint64_t kLargestJsonExactInteger = std::uint64_t{1} << 53;

}  // namespace hsmc::io
