// SPDX-License-Identifier: MIT
#include "StudyFile.h"

#include "QtText.h"

#include "BoundedReader.h"
#include "JsonFieldReader.h"
#include "JsonWriter.h"
#include "Preset.h"
#include "SafeFile.h"
#include "StrictJson.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

namespace hsmc::io {

namespace {

const QString kSchema = QStringLiteral("hsmc-lab-study");
constexpr int kSchemaVersion = 1;
// Seeds are whole JSON numbers; beyond 2^53 a double (what every JSON reader holds) skips integers.
constexpr double kMaxSeed = 9007199254740992.0;

QString parseErrorText(const QByteArray& json, const QJsonParseError& e)
{
    const qsizetype offset = std::clamp<qsizetype>(e.offset, 0, json.size());
    const qsizetype line = json.left(offset).count('\n') + 1;
    const qsizetype column = offset - (json.lastIndexOf('\n', offset - 1) + 1) + 1;
    return QStringLiteral("not JSON: %1 at offset %2 (line %3, column %4)")
        .arg(e.errorString())
        .arg(e.offset)
        .arg(line)
        .arg(column);
}

// "base": a built-in preset's file name, a path relative to the study file, or a preset object.
core::Scenario readBase(const JsonFieldReader& r, const QString& baseDir)
{
    const QJsonValue v = r.need(QStringLiteral("base"));
    PresetResult preset;
    if (v.isObject()) {
        preset = presetFromJson(QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact));
        if (!preset.ok()) JsonFieldReader::refuse(QStringLiteral("base: ") + preset.error);
    } else if (v.isString()) {
        const QString name = v.toString();
        if (name.isEmpty()) JsonFieldReader::refuse(QStringLiteral("base: must name a preset, got an empty string"));
        QString path;
        const QString builtIn = QStringLiteral(":/presets/") + name;
        if (name.startsWith(u':')) {
            path = name;
        } else if (builtInPresets().contains(builtIn)) {
            path = builtIn;
        } else if (QFileInfo(name).isAbsolute()) {
            // A study handed to someone else must still work: only paths beside the study file.
            JsonFieldReader::refuse(
                QStringLiteral("base: '%1' is an absolute path; give a built-in preset's file name or a path "
                               "relative to the study file")
                    .arg(name));
        } else if (baseDir.isEmpty()) {
            JsonFieldReader::refuse(
                QStringLiteral("base: '%1' is not a built-in preset (a relative path needs a study file to be "
                               "relative to)")
                    .arg(name));
        } else {
            path = QDir(baseDir).filePath(name);
        }
        preset = loadPreset(path);
        if (!preset.ok()) JsonFieldReader::refuse(QStringLiteral("base ('%1'): %2").arg(name, preset.error));
    } else {
        JsonFieldReader::refuse(QStringLiteral("base: must be a preset's file name or a preset object, got ") +
                                JsonFieldReader::describe(v));
    }
    // A study compares fixed scenarios; a kick at some sample would be applied to every cell unseen.
    if (!preset.events.empty())
        JsonFieldReader::refuse(
            QStringLiteral("base: the preset has events (kicks or edits during the run); a "
                           "study's base must not have any"));
    return *preset.scenario;
}

core::GridAxis readAxis(const JsonFieldReader& a)
{
    a.onlyKnownKeys({"name", "from", "to", "points", "spacing"});
    core::GridAxis axis;
    axis.name = a.string(QStringLiteral("name")).toStdString();
    axis.lo = a.number(QStringLiteral("from"));
    axis.hi = a.number(QStringLiteral("to"));
    axis.points = a.wholeNumber(QStringLiteral("points"));
    if (axis.points < 2)
        JsonFieldReader::refuse(
            QStringLiteral("%1: must be at least 2, got %2").arg(a.where(QStringLiteral("points"))).arg(axis.points));
    if (a.has(QStringLiteral("spacing"))) {
        const QString s = a.string(QStringLiteral("spacing"));
        if (s == QLatin1String("linear"))
            axis.spacing = core::Spacing::Linear;
        else if (s == QLatin1String("log"))
            axis.spacing = core::Spacing::Log;
        else
            JsonFieldReader::refuse(QStringLiteral("%1: must be \"linear\" or \"log\", got the string \"%2\"")
                                        .arg(a.where(QStringLiteral("spacing")), s));
    }
    return axis;
}

core::RandomVariable readVariable(const JsonFieldReader& v)
{
    core::RandomVariable var;
    const QString kind = v.string(QStringLiteral("distribution"));
    if (kind == QLatin1String("uniform")) {
        v.onlyKnownKeys({"name", "distribution", "low", "high"});
        var.kind = core::DistributionKind::Uniform;
        var.a = v.number(QStringLiteral("low"));
        var.b = v.number(QStringLiteral("high"));
    } else if (kind == QLatin1String("normal")) {
        v.onlyKnownKeys({"name", "distribution", "mean", "sd"});
        var.kind = core::DistributionKind::Normal;
        var.a = v.number(QStringLiteral("mean"));
        var.b = v.number(QStringLiteral("sd"));
    } else {
        JsonFieldReader::refuse(QStringLiteral("%1: must be \"uniform\" or \"normal\", got the string \"%2\"")
                                    .arg(v.where(QStringLiteral("distribution")), kind));
    }
    var.name = v.string(QStringLiteral("name")).toStdString();
    return var;
}

JsonFieldReader element(const QJsonArray& array, qsizetype i, const QString& where)
{
    const QString path = QStringLiteral("%1[%2]").arg(where).arg(i);
    if (!array.at(i).isObject())
        JsonFieldReader::refuse(path + QStringLiteral(": must be an object, got ") +
                                JsonFieldReader::describe(array.at(i)));
    return JsonFieldReader(array.at(i).toObject(), path);
}

// The core names a study's parts in words ("x axis (c9): …"); a file's reader names its fields.
QString inFileTerms(QString why)
{
    static const QRegularExpression variable(QStringLiteral("^random variable (\\d+)"));
    if (const auto m = variable.match(why); m.hasMatch())
        return why.replace(0, m.capturedLength(),
                           QStringLiteral("monte_carlo.vary[%1]").arg(m.captured(1).toInt() - 1));
    const std::pair<const char*, const char*> words[] = {
        {"x axis", "grid.axes[0]"},
        {"y axis", "grid.axes[1]"},
        {"base scenario:", "base:"},
        {"success:", "success.settle_within:"},
        {"a grid study", "grid.axes: a grid study"},
        {"a Monte-Carlo study", "monte_carlo.runs: a Monte-Carlo study"}};
    for (const auto& [core, file] : words)
        if (why.startsWith(QLatin1String(core)))
            return why.replace(0, qsizetype(std::strlen(core)), QLatin1String(file));
    return why;
}

StudyDocument readStudy(const JsonFieldReader& r, const QString& baseDir)
{
    r.onlyKnownKeys({"schema", "schema_version", "name", "description", "base", "duration", "grid", "monte_carlo",
                     "seed", "seed_per_cell", "success", "colour_by"});
    const QString schema = r.string(QStringLiteral("schema"));
    if (schema != kSchema)
        JsonFieldReader::refuse(QStringLiteral("schema: must be \"%1\", got the string \"%2\"").arg(kSchema, schema));
    const int version = r.wholeNumber(QStringLiteral("schema_version"));
    if (version != kSchemaVersion)
        JsonFieldReader::refuse(
            QStringLiteral("schema_version: this HSMC Lab reads version %1, got %2").arg(kSchemaVersion).arg(version));

    StudyDocument doc;
    core::StudySpec& s = doc.spec;
    if (r.has(QStringLiteral("name"))) s.name = r.string(QStringLiteral("name")).toStdString();
    if (r.has(QStringLiteral("description"))) s.description = r.string(QStringLiteral("description")).toStdString();
    s.base = readBase(r, baseDir);
    if (r.has(QStringLiteral("duration"))) {
        s.base.duration = r.number(QStringLiteral("duration"));
        if (!(s.base.duration > 0.0))
            JsonFieldReader::refuse(QStringLiteral("duration: must be positive, got %1").arg(s.base.duration));
    }

    const bool grid = r.has(QStringLiteral("grid"));
    const bool mc = r.has(QStringLiteral("monte_carlo"));
    if (grid == mc)
        JsonFieldReader::refuse(grid ? QStringLiteral("grid, monte_carlo: a study is one or the other, not both")
                                     : QStringLiteral("grid: missing (a study needs \"grid\" or \"monte_carlo\")"));
    if (grid) {
        s.form = core::StudyForm::Grid;
        const JsonFieldReader g = r.child(QStringLiteral("grid"));
        g.onlyKnownKeys({"axes"});
        const QJsonArray axes = g.array(QStringLiteral("axes"));
        if (axes.isEmpty() || axes.size() > 2)
            JsonFieldReader::refuse(QStringLiteral("grid.axes: must have one or two axes, got %1").arg(axes.size()));
        for (qsizetype i = 0; i < axes.size(); ++i)
            s.axes.push_back(readAxis(element(axes, i, QStringLiteral("grid.axes"))));
    } else {
        s.form = core::StudyForm::MonteCarlo;
        const JsonFieldReader m = r.child(QStringLiteral("monte_carlo"));
        m.onlyKnownKeys({"runs", "vary"});
        const int runs = m.wholeNumber(QStringLiteral("runs"));
        if (runs < 1) JsonFieldReader::refuse(QStringLiteral("monte_carlo.runs: must be at least 1, got %1").arg(runs));
        s.runs = static_cast<std::size_t>(runs);
        if (m.has(QStringLiteral("vary"))) {
            const QJsonArray vary = m.array(QStringLiteral("vary"));
            for (qsizetype i = 0; i < vary.size(); ++i)
                s.random.push_back(readVariable(element(vary, i, QStringLiteral("monte_carlo.vary"))));
        }
    }

    if (r.has(QStringLiteral("seed"))) {
        const double seed = r.number(QStringLiteral("seed"));
        if (seed < 0.0 || seed > kMaxSeed || seed != std::floor(seed))
            JsonFieldReader::refuse(
                QStringLiteral("seed: must be a whole number from 0 to 2^53, got %1").arg(qs(jsonNumber(seed))));
        s.seed = static_cast<std::uint64_t>(seed);
    }
    if (r.has(QStringLiteral("seed_per_cell"))) s.perCellSeed = r.boolean(QStringLiteral("seed_per_cell"));
    if (r.has(QStringLiteral("success"))) {
        const JsonFieldReader su = r.child(QStringLiteral("success"));
        su.onlyKnownKeys({"settle_within"});
        s.success.settleWithin = su.number(QStringLiteral("settle_within"));
        if (!(s.success.settleWithin > 0.0))
            JsonFieldReader::refuse(
                QStringLiteral("success.settle_within: must be positive, got %1").arg(s.success.settleWithin));
    }
    if (r.has(QStringLiteral("colour_by"))) {
        doc.colourBy = r.string(QStringLiteral("colour_by"));
        if (!core::metricFromId(doc.colourBy.toStdString())) {
            QStringList ids;
            for (const auto m : core::kStudyMetrics) ids << qs(core::metricId(m));
            JsonFieldReader::refuse(QStringLiteral("colour_by: must be one of %1, got the string \"%2\"")
                                        .arg(ids.join(QStringLiteral(", ")), doc.colourBy));
        }
    }
    if (auto why = core::validate(s)) JsonFieldReader::refuse(inFileTerms(qs(*why)));
    return doc;
}

// The base's preset text as a member of the study object: its lines indented one level more.
std::string embedded(const QByteArray& presetJson)
{
    QByteArray text = presetJson.trimmed();
    text.replace("\n", "\n  ");
    return text.toStdString();
}

}  // namespace

StudyResult studyFromJson(const QByteArray& json, const QString& baseDir)
{
    StudyResult result;
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        result.error = parseErrorText(json, parseError);
        return result;
    }
    if (auto why = StrictJson::check(json)) {
        result.error = QStringLiteral("not valid JSON: ") + *why;
        return result;
    }
    if (!doc.isObject()) {
        result.error = QStringLiteral("not a study: the top level must be a JSON object { … }");
        return result;
    }
    try {
        result.study = readStudy(JsonFieldReader(doc.object(), {}), baseDir);
    } catch (const JsonRefusal& refusal) {
        result.error = refusal.why;
    }
    return result;
}

StudyResult loadStudy(const QString& path)
{
    QString error;
    BoundedReader::Limits limits;
    limits.maxBytes = kMaxStudyBytes;
    limits.what = QStringLiteral("a study");
    const auto bytes = BoundedReader::read(path, limits, &error);
    StudyResult r;
    if (!bytes) {
        r.error = error;
        return r;
    }
    if (bytes->isEmpty()) {
        r.error = QStringLiteral("%1 is empty (nothing was loaded)").arg(path);
        return r;
    }
    // A resource's relative base is another resource beside it; a file's, a file beside it.
    r = studyFromJson(*bytes, QFileInfo(path).absolutePath());
    if (!r.study) r.error = QStringLiteral("%1: %2").arg(path, r.error);
    return r;
}

QByteArray studyToJson(const StudyDocument& doc)
{
    const core::StudySpec& s = doc.spec;
    JsonWriter w;
    w.beginObject();
    w.field("schema", kSchema);
    w.field("schema_version", kSchemaVersion);
    if (!s.name.empty()) w.field("name", qs(s.name));
    if (!s.description.empty()) w.field("description", qs(s.description));
    w.rawField("base", embedded(presetToJson(s.base)));
    if (s.form == core::StudyForm::Grid) {
        w.beginObject("grid").beginArray("axes");
        for (const auto& a : s.axes) {
            w.beginObject();
            w.field("name", qs(a.name)).field("from", a.lo).field("to", a.hi).field("points", a.points);
            w.field("spacing", a.spacing == core::Spacing::Log ? "log" : "linear");
            w.endObject();
        }
        w.endArray().endObject();
    } else {
        w.beginObject("monte_carlo");
        w.rawField("runs", std::to_string(s.runs));
        w.beginArray("vary");
        for (const auto& v : s.random) {
            w.beginObject();
            w.field("name", qs(v.name));
            if (v.kind == core::DistributionKind::Uniform)
                w.field("distribution", "uniform").field("low", v.a).field("high", v.b);
            else
                w.field("distribution", "normal").field("mean", v.a).field("sd", v.b);
            w.endObject();
        }
        w.endArray().endObject();
    }
    w.rawField("seed", std::to_string(s.seed));
    w.field("seed_per_cell", s.perCellSeed);
    w.beginObject("success").field("settle_within", s.success.settleWithin).endObject();
    w.field("colour_by", doc.colourBy);
    w.endObject();
    return w.finish();
}

bool saveStudy(const QString& path, const StudyDocument& doc, QString* error)
{
    // A file that would be refused on loading is not worth writing: say so now.
    if (auto why = core::validate(doc.spec)) {
        if (error) *error = QStringLiteral("%1 was NOT saved: %2").arg(path, qs(*why));
        return false;
    }
    return writeFileAtomically(path, studyToJson(doc), error);
}

QStringList builtInStudies()
{
    QStringList paths;
    const QDir dir(QStringLiteral(":/studies"));
    for (const QString& f : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        paths << QStringLiteral(":/studies/") + f;
    return paths;
}

}  // namespace hsmc::io
