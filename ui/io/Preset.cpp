// SPDX-License-Identifier: MIT
#include "Preset.h"

#include "BoundedReader.h"
#include "PresetWriter.h"
#include "StrictJson.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>

namespace hsmc::io {

PresetResult presetFromJson(const QByteArray& json)
{
    PresetResult result;
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        // Offsets are what Qt gives; line and column are what an editor shows.
        const qsizetype offset = std::clamp<qsizetype>(parseError.offset, 0, json.size());
        const qsizetype line = json.left(offset).count('\n') + 1;
        const qsizetype column = offset - (json.lastIndexOf('\n', offset - 1) + 1) + 1;
        result.error = QStringLiteral("not JSON: %1 at offset %2 (line %3, column %4)")
                           .arg(parseError.errorString())
                           .arg(parseError.offset)
                           .arg(line)
                           .arg(column);
        return result;
    }
    if (auto why = StrictJson::check(json)) {
        result.error = QStringLiteral("not valid JSON: ") + *why;
        return result;
    }
    if (!doc.isObject()) {
        result.error = QStringLiteral("not a preset: the top level must be a JSON object { … }");
        return result;
    }
    return PresetSchema::read(doc.object());
}

PresetResult loadPreset(const QString& path)
{
    QString error;
    BoundedReader::Limits limits;
    limits.maxBytes = kMaxPresetBytes;
    limits.what = QStringLiteral("a preset");
    const auto bytes = BoundedReader::read(path, limits, &error);
    if (!bytes) {
        PresetResult r;
        r.error = error;
        return r;
    }
    if (bytes->isEmpty()) {
        PresetResult r;
        r.error = QStringLiteral("%1 is empty (nothing was loaded)").arg(path);
        return r;
    }
    return presetFromJson(*bytes);
}

QByteArray presetToJson(const core::Scenario& s)
{
    return PresetWriter::toJson({s, {}, {}, {}});
}

QByteArray presetToJson(const core::Scenario& s, const PresetInfo& info)
{
    return PresetWriter::toJson({s, info, {}, {}});
}

QByteArray presetToJson(const PresetDocument& doc)
{
    return PresetWriter::toJson(doc);
}

bool savePreset(const QString& path, const core::Scenario& s, QString* error)
{
    return savePreset(path, PresetDocument{s, {}, {}, {}}, error);
}

bool savePreset(const QString& path, const core::Scenario& s, const PresetInfo& info, QString* error)
{
    return savePreset(path, PresetDocument{s, info, {}, {}}, error);
}

bool savePreset(const QString& path, const PresetDocument& doc, QString* error)
{
    // A file that would be refused on loading is not worth writing: say so now.
    if (auto why = core::validate(doc.scenario)) {
        if (error) *error = QStringLiteral("%1 was NOT saved: %2").arg(path, QString::fromStdString(*why));
        return false;
    }
    return writeFileAtomically(path, PresetWriter::toJson(doc), error);
}

QStringList builtInPresets()
{
    return BuiltinPresets::paths();
}

QString defaultPresetPath()
{
    return BuiltinPresets::defaultPath();
}

QString defaultPresetFor(std::string_view plantId)
{
    return BuiltinPresets::defaultFor(plantId);
}

PresetInfo presetInfo(const QByteArray& json)
{
    const QJsonObject o = QJsonDocument::fromJson(json).object();
    return {o.value(QStringLiteral("name")).toString(), o.value(QStringLiteral("description")).toString()};
}

PresetInfo presetInfoFromFile(const QString& path)
{
    BoundedReader::Limits limits;
    limits.maxBytes = kMaxPresetBytes;
    limits.idleTimeoutMs = 1000;  // a menu label is not worth waiting for
    const auto bytes = BoundedReader::read(path, limits);
    return bytes ? presetInfo(*bytes) : PresetInfo{};
}

}  // namespace hsmc::io
