#include "Preset.h"

#include "BoundedReader.h"
#include "JsonWriter.h"
#include "model/Format.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>

#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace hsmc::io {

namespace {

// A preset larger than this is not one of ours; refusing early keeps a mistaken "open" of a
// big file from reading it all into memory.
constexpr qint64 kMaxPresetBytes = 1 << 20;

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}
QString qnum(double v)
{
    return qs(core::num(v));
}

// ---- reading ------------------------------------------------------------------------------
// The reader throws Refusal at the first problem; presetFromJson catches it at its boundary,
// so every helper can stay a plain "get this or say why" without threading errors through.
struct Refusal {
    QString why;
};
[[noreturn]] void refuse(QString why)
{
    throw Refusal{std::move(why)};
}

QString join(const QString& path, const QString& key)
{
    return path.isEmpty() ? key : path + u'.' + key;
}

// What a user wrote, for "got …" in a message.
QString describe(const QJsonValue& v)
{
    switch (v.type()) {
        case QJsonValue::Null:
            return QStringLiteral("null");
        case QJsonValue::Bool:
            return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        case QJsonValue::Double:
            return qnum(v.toDouble());
        case QJsonValue::String: {
            QString t = v.toString();
            if (t.size() > 40) t = t.left(40) + QStringLiteral("…");
            return QStringLiteral("the string \"%1\"").arg(t);
        }
        case QJsonValue::Array:
            return QStringLiteral("an array");
        case QJsonValue::Object:
            return QStringLiteral("an object");
        case QJsonValue::Undefined:
            break;
    }
    return QStringLiteral("nothing");
}

/// Refuses the first key of o that is not in known (and not in optional).
void onlyKnownKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> known)
{
    for (auto it = o.begin(); it != o.end(); ++it) {
        bool found = false;
        for (const char* k : known) found = found || it.key() == QLatin1String(k);
        if (!found) refuse(QStringLiteral("unknown field '%1'").arg(join(path, it.key())));
    }
}

QJsonValue need(const QJsonObject& o, const QString& path, const QString& key)
{
    const auto it = o.find(key);
    if (it == o.end()) refuse(join(path, key) + QStringLiteral(": missing"));
    return *it;
}

QJsonObject needObject(const QJsonObject& o, const QString& path, const QString& key)
{
    const QJsonValue v = need(o, path, key);
    if (!v.isObject()) refuse(join(path, key) + QStringLiteral(": must be an object, got ") + describe(v));
    return v.toObject();
}

using Rule = std::function<bool(double)>;
const Rule kAny = [](double) { return true; };
const Rule kPositive = [](double v) { return v > 0.0; };
const Rule kNonNegative = [](double v) { return v >= 0.0; };
const Rule kNonZero = [](double v) { return v != 0.0; };
// core::validate(SimulationConfig): a tolerance a double can resolve, and not above 1.
const Rule kTolerance = [](double v) { return v >= 1e-15 && v <= 1.0; };

// `rule` is the words after "must be", e.g. "a number > 0"; the value must also be finite
// (JSON has no inf or nan, but a parser may turn 1e999 into inf).
double number(const QJsonValue& v, const QString& where, const char* rule, const Rule& ok)
{
    if (!v.isDouble() || !std::isfinite(v.toDouble()) || !ok(v.toDouble()))
        refuse(QStringLiteral("%1: must be %2, got %3").arg(where, QString::fromUtf8(rule), describe(v)));
    return v.toDouble();
}

double numberField(const QJsonObject& o, const QString& path, const QString& key, const char* rule, const Rule& ok)
{
    return number(need(o, path, key), join(path, key), rule, ok);
}

// An integral number in [lo, hi].
int integerField(const QJsonObject& o, const QString& path, const QString& key, int lo, int hi)
{
    const QString where = join(path, key);
    const QJsonValue v = need(o, path, key);
    const double d = v.toDouble();
    if (!v.isDouble() || !std::isfinite(d) || d != std::floor(d) || d < lo || d > hi)
        refuse(QStringLiteral("%1: must be a whole number from %2 to %3, got %4")
                   .arg(where, QString::number(lo), QString::number(hi), describe(v)));
    return static_cast<int>(d);
}

bool boolField(const QJsonObject& o, const QString& path, const QString& key)
{
    const QJsonValue v = need(o, path, key);
    if (!v.isBool()) refuse(join(path, key) + QStringLiteral(": must be true or false, got ") + describe(v));
    return v.toBool();
}

QString stringField(const QJsonObject& o, const QString& path, const QString& key)
{
    const QJsonValue v = need(o, path, key);
    if (!v.isString()) refuse(join(path, key) + QStringLiteral(": must be a string, got ") + describe(v));
    return v.toString();
}

// An array of exactly `count` numbers; countWhy says why that many ("the Pendubot needs 4 values").
std::vector<double> numbersField(const QJsonObject& o, const QString& path, const QString& key, int count,
                                 const QString& countWhy, const char* rule, const Rule& ok)
{
    const QString where = join(path, key);
    const QJsonValue v = need(o, path, key);
    if (!v.isArray()) refuse(QStringLiteral("%1: must be an array of numbers, got %2").arg(where, describe(v)));
    const QJsonArray a = v.toArray();
    if (a.size() != count) refuse(QStringLiteral("%1: %2, got %3").arg(where, countWhy, QString::number(a.size())));
    std::vector<double> out;
    for (qsizetype i = 0; i < a.size(); ++i)
        out.push_back(number(a.at(i), QStringLiteral("%1[%2]").arg(where).arg(i), rule, ok));
    return out;
}

QString values(int n)
{
    return n == 1 ? QStringLiteral("1 value") : QStringLiteral("%1 values").arg(n);
}

// A seed: a whole number 0..2^53, or a decimal string for any 64-bit value (see Preset.h).
std::uint64_t seedField(const QJsonObject& o, const QString& path)
{
    const QString where = join(path, QStringLiteral("seed"));
    const QJsonValue v = need(o, path, QStringLiteral("seed"));
    const QString rule = QStringLiteral(
        "%1: must be a whole number from 0 to 2^53 or a decimal string up to "
        "18446744073709551615, got %2");
    if (v.isDouble()) {
        // Qt keeps integer tokens as qint64: read those exactly, so 2^53 + 1 is refused
        // instead of being rounded to a different seed.
        const qint64 asInt = v.toInteger(-1);
        const double d = v.toDouble();
        if (asInt >= 0 && static_cast<std::uint64_t>(asInt) <= kLargestJsonExactInteger &&
            static_cast<double>(asInt) == d)
            return static_cast<std::uint64_t>(asInt);
        const bool tooBig = asInt > static_cast<qint64>(kLargestJsonExactInteger) ||
                            (d > static_cast<double>(kLargestJsonExactInteger) && d == std::floor(d));
        if (tooBig)
            refuse(where + QStringLiteral(": numbers above 2^53 are not exact in JSON; write the seed as a "
                                          "decimal string, e.g. \"%1\"")
                               .arg(asInt > 0 ? QString::number(asInt) : qnum(d)));
        refuse(rule.arg(where, describe(v)));
    }
    if (v.isString()) {
        const QByteArray text = v.toString().toLatin1();
        std::uint64_t seed = 0;
        const char* end = text.constData() + text.size();
        auto [ptr, ec] = std::from_chars(text.constData(), end, seed);
        // from_chars accepts no sign, spaces or prefix for unsigned: digits only, as documented.
        if (text.isEmpty() || ec != std::errc{} || ptr != end) refuse(rule.arg(where, describe(v)));
        return seed;
    }
    refuse(rule.arg(where, describe(v)));
}

core::ControllerParams readController(const QJsonObject& root, const QString& key, const core::Plant& plant)
{
    const QJsonObject o = needObject(root, {}, key);
    onlyKnownKeys(o, key, {"c", "lambda", "k", "eta", "dbar", "mismatch", "s_scale", "fuzzy", "singular_threshold"});
    const int n = plant.subsystems();
    const QString who =
        QString::fromUtf8(plant.displayName().data(), static_cast<qsizetype>(plant.displayName().size()));
    core::ControllerParams p;
    p.n = n;
    const auto c =
        numbersField(o, key, QStringLiteral("c"), n,
                     QStringLiteral("the %1 has %2 subsystems, so %3 are needed").arg(who).arg(n).arg(values(n)),
                     "a number > 0", kPositive);
    const auto lambda = numbersField(
        o, key, QStringLiteral("lambda"), n - 1,
        QStringLiteral("the %1 has %2 subsystems, so %3 (n − 1) are needed").arg(who).arg(n).arg(values(n - 1)),
        "a non-zero number", kNonZero);
    p.k = numberField(o, key, QStringLiteral("k"), "a number ≥ 0", kNonNegative);
    p.eta = numberField(o, key, QStringLiteral("eta"), "a number ≥ 0", kNonNegative);
    const auto dbar =
        numbersField(o, key, QStringLiteral("dbar"), n,
                     QStringLiteral("the %1 has %2 subsystems, so %3 are needed").arg(who).arg(n).arg(values(n)),
                     "a number ≥ 0", kNonNegative);
    const QString mismatch = stringField(o, key, QStringLiteral("mismatch"));
    const auto m = core::mismatchFromString(mismatch.toStdString());
    if (!m)
        refuse(join(key, QStringLiteral("mismatch")) + QStringLiteral(": must be \"sgn\", \"sat\" or \"none\", got ") +
               describe(mismatch));
    p.mismatch = *m;
    p.sScale = numberField(o, key, QStringLiteral("s_scale"), "a number > 0", kPositive);

    const QString fpath = join(key, QStringLiteral("fuzzy"));
    const QJsonObject f = needObject(o, key, QStringLiteral("fuzzy"));
    onlyKnownKeys(f, fpath, {"peaks", "centres", "k1"});
    const QString seven = QStringLiteral("needs %1 (one per fuzzy set A..G)").arg(values(core::kFuzzySets));
    const auto peaks = numbersField(f, fpath, QStringLiteral("peaks"), core::kFuzzySets, seven, "a number", kAny);
    for (int j = 1; j < core::kFuzzySets; ++j)
        if (!(peaks[j] > peaks[j - 1]))
            refuse(
                QStringLiteral("%1.peaks[%2]: must be greater than peaks[%3] (the peaks increase from A to G; got %4 "
                               "after %5)")
                    .arg(fpath)
                    .arg(j)
                    .arg(j - 1)
                    .arg(qnum(peaks[j]), qnum(peaks[j - 1])));
    const auto centres = numbersField(f, fpath, QStringLiteral("centres"), core::kFuzzySets, seven, "a number", kAny);
    p.fuzzy.k1 = numberField(f, fpath, QStringLiteral("k1"), "a number > 0", kPositive);

    // Optional: a safety threshold of the core, not something a preset normally changes.
    if (o.contains(QStringLiteral("singular_threshold")))
        p.singularThreshold = numberField(o, key, QStringLiteral("singular_threshold"), "a number > 0", kPositive);

    for (int i = 0; i < n; ++i) {
        p.c[i] = c[i];
        p.dbar[i] = dbar[i];
    }
    for (int i = 0; i + 1 < n; ++i) p.lambda[i] = lambda[i];
    for (int j = 0; j < core::kFuzzySets; ++j) {
        p.fuzzy.peaks[j] = peaks[j];
        p.fuzzy.centres[j] = centres[j];
    }
    // The checks above name JSON fields; the core's own validation stays the last word.
    if (auto why = core::validate(p)) refuse(key + QStringLiteral(": ") + qs(*why));
    return p;
}

core::SimulationConfig readSimulation(const QJsonObject& root)
{
    const QString path = QStringLiteral("simulation");
    const QJsonObject o = needObject(root, {}, path);
    onlyKnownKeys(o, path, {"ts", "substeps", "integrator", "abs_tol", "rel_tol", "divergence_limit", "disturbance"});
    core::SimulationConfig c;
    c.ts = numberField(o, path, QStringLiteral("ts"), "a number > 0 and at most 1 (seconds)",
                       [](double v) { return v > 0.0 && v <= 1.0; });
    c.substeps = integerField(o, path, QStringLiteral("substeps"), 1, 10000);
    const QString integrator = stringField(o, path, QStringLiteral("integrator"));
    if (integrator == QLatin1String("rk4"))
        c.integrator = core::Integrator::Rk4;
    else if (integrator == QLatin1String("controlled"))
        c.integrator = core::Integrator::Controlled;
    else
        refuse(QStringLiteral("simulation.integrator: must be \"rk4\" or \"controlled\", got ") + describe(integrator));
    c.absTol = numberField(o, path, QStringLiteral("abs_tol"), "a number from 1e-15 to 1", kTolerance);
    c.relTol = numberField(o, path, QStringLiteral("rel_tol"), "a number from 1e-15 to 1", kTolerance);
    if (o.contains(QStringLiteral("divergence_limit")))
        c.divergenceLimit = numberField(o, path, QStringLiteral("divergence_limit"), "a number > 0", kPositive);

    const QString dpath = join(path, QStringLiteral("disturbance"));
    const QJsonObject d = needObject(o, path, QStringLiteral("disturbance"));
    onlyKnownKeys(d, dpath, {"on", "amplitude", "seed"});
    c.disturbance = boolField(d, dpath, QStringLiteral("on"));
    c.amplitude = numberField(d, dpath, QStringLiteral("amplitude"), "a number ≥ 0", kNonNegative);
    c.seed = seedField(d, dpath);
    if (auto why = core::validate(c)) refuse(path + QStringLiteral(": ") + qs(*why));
    return c;
}

core::Scenario readScenario(const QJsonObject& root)
{
    // The version comes first: a newer file may have fields this reader does not know, and
    // "newer than this HSMC Lab" is the useful message then, not "unknown field".
    const QJsonValue version = root.value(QStringLiteral("schema_version"));
    if (version.isUndefined())
        refuse(QStringLiteral("schema_version: missing (this HSMC Lab writes %1)").arg(kPresetSchemaVersion));
    if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toDouble() < 1)
        refuse(QStringLiteral("schema_version: must be a whole number ≥ 1, got ") + describe(version));
    if (version.toDouble() > kPresetSchemaVersion)
        refuse(QStringLiteral("schema_version %1 is newer than this HSMC Lab understands (%2)")
                   .arg(qnum(version.toDouble()))
                   .arg(kPresetSchemaVersion));

    onlyKnownKeys(
        root, {},
        {"schema_version", "name", "description", "plant", "x0", "duration", "hrsmc", "hrfsmc", "simulation"});
    for (const char* text : {"name", "description"})
        if (root.contains(QLatin1String(text))) (void)stringField(root, {}, QLatin1String(text));

    core::Scenario s;
    const QJsonObject plantObj = needObject(root, {}, QStringLiteral("plant"));
    onlyKnownKeys(plantObj, QStringLiteral("plant"), {"id", "parameters"});
    const QString id = stringField(plantObj, QStringLiteral("plant"), QStringLiteral("id"));
    std::shared_ptr<const core::Plant> defaults;
    try {
        defaults = core::makePlant(id.toStdString());
    } catch (const std::invalid_argument&) {
        QStringList known;
        for (const auto& k : core::plantIds()) known << qs(k);
        refuse(QStringLiteral("plant.id: unknown plant \"%1\" (known: %2)").arg(id, known.join(QStringLiteral(", "))));
    }

    // Every parameter is written out so a file says what it runs; only the values that differ
    // from the paper's are kept as overrides, so a paper preset loads as Scenario::paper().
    const QString ppath = QStringLiteral("plant.parameters");
    const QJsonObject params = needObject(plantObj, QStringLiteral("plant"), QStringLiteral("parameters"));
    const auto list = defaults->parameters();
    for (auto it = params.begin(); it != params.end(); ++it) {
        bool found = false;
        for (const auto& p : list) found = found || it.key() == qs(p.name);
        if (!found) refuse(QStringLiteral("unknown field '%1.%2'").arg(ppath, it.key()));
    }
    for (const auto& p : list) {
        const double v = numberField(params, ppath, qs(p.name), "a number > 0", kPositive);
        if (v != p.value) s.plantParams[p.name] = v;
    }
    s.plant = id.toStdString();
    std::shared_ptr<const core::Plant> plant;
    try {
        plant = core::makePlant(s.plant, s.plantParams);
    } catch (const std::invalid_argument& e) {
        refuse(ppath + QStringLiteral(": ") + qs(e.what()));
    }

    const QString who =
        QString::fromUtf8(plant->displayName().data(), static_cast<qsizetype>(plant->displayName().size()));
    const auto x0 = numbersField(root, {}, QStringLiteral("x0"), plant->states(),
                                 QStringLiteral("the %1 needs %2").arg(who, values(plant->states())), "a number", kAny);
    for (int j = 0; j < plant->states(); ++j) s.x0[j] = x0[j];
    s.duration = numberField(root, {}, QStringLiteral("duration"), "a number > 0 (seconds)", kPositive);
    s.lanes[0].params = readController(root, QStringLiteral("hrsmc"), *plant);
    s.lanes[1].params = readController(root, QStringLiteral("hrfsmc"), *plant);
    s.sim = readSimulation(root);
    if (auto why = core::validate(s)) refuse(qs(*why));
    return s;
}

// ---- writing ------------------------------------------------------------------------------

void writeController(JsonWriter& w, std::string_view key, const core::ControllerParams& p)
{
    const auto n = static_cast<std::size_t>(std::clamp(p.n, 1, core::kMaxSubsystems));
    w.beginObject(key);
    w.field("c", std::span<const double>(p.c.data(), n));
    w.field("lambda", std::span<const double>(p.lambda.data(), n - 1));
    w.field("k", p.k);
    w.field("eta", p.eta);
    w.field("dbar", std::span<const double>(p.dbar.data(), n));
    w.field("mismatch", QString::fromUtf8(core::toString(p.mismatch).data()));
    w.field("s_scale", p.sScale);
    w.beginObject("fuzzy");
    w.field("peaks", std::span<const double>(p.fuzzy.peaks));
    w.field("centres", std::span<const double>(p.fuzzy.centres));
    w.field("k1", p.fuzzy.k1);
    w.endObject();
    w.field("singular_threshold", p.singularThreshold);
    w.endObject();
}

}  // namespace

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
    if (!doc.isObject()) {
        result.error = QStringLiteral("not a preset: the top level must be a JSON object { … }");
        return result;
    }
    try {
        result.scenario = readScenario(doc.object());
    } catch (const Refusal& r) {
        result.error = r.why;
    }
    return result;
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
    return presetToJson(s, PresetInfo{});
}

QByteArray presetToJson(const core::Scenario& s, const PresetInfo& info)
{
    JsonWriter w;
    w.beginObject();
    w.field("schema_version", kPresetSchemaVersion);
    if (!info.name.isEmpty()) w.field("name", info.name);
    if (!info.description.isEmpty()) w.field("description", info.description);

    // Every parameter with its value in effect. An invalid scenario still writes what it holds
    // (the caller may want to look at it), so fall back step by step instead of throwing.
    std::vector<std::pair<std::string, double>> params;
    int states = core::kMaxStates;
    try {
        std::shared_ptr<const core::Plant> plant;
        try {
            plant = core::makePlant(s.plant, s.plantParams);
        } catch (const std::invalid_argument&) {
            plant = core::makePlant(s.plant);
        }
        states = plant->states();
        for (const auto& p : plant->parameters()) {
            const auto o = s.plantParams.find(p.name);
            params.emplace_back(p.name, o == s.plantParams.end() ? p.value : o->second);
        }
    } catch (const std::invalid_argument&) {
        for (const auto& [name, value] : s.plantParams) params.emplace_back(name, value);
    }
    w.beginObject("plant");
    w.field("id", QString::fromStdString(s.plant));
    w.beginObject("parameters");
    for (const auto& [name, value] : params) w.field(name, value);
    w.endObject();
    w.endObject();

    w.field("x0", std::span<const double>(s.x0.data(), static_cast<std::size_t>(states)));
    w.field("duration", s.duration);
    writeController(w, "hrsmc", s.lanes[0].params);
    writeController(w, "hrfsmc", s.lanes[1].params);

    w.beginObject("simulation");
    w.field("ts", s.sim.ts);
    w.field("substeps", s.sim.substeps);
    w.field("integrator", s.sim.integrator == core::Integrator::Rk4 ? "rk4" : "controlled");
    w.field("abs_tol", s.sim.absTol);
    w.field("rel_tol", s.sim.relTol);
    w.field("divergence_limit", s.sim.divergenceLimit);
    w.beginObject("disturbance");
    w.field("on", s.sim.disturbance);
    w.field("amplitude", s.sim.amplitude);
    const std::string seed = std::to_string(s.sim.seed);
    w.rawField("seed", s.sim.seed <= kLargestJsonExactInteger ? seed : "\"" + seed + "\"");
    w.endObject();
    w.endObject();

    w.endObject();
    return w.finish();
}

bool savePreset(const QString& path, const core::Scenario& s, QString* error)
{
    return savePreset(path, s, PresetInfo{}, error);
}

bool savePreset(const QString& path, const core::Scenario& s, const PresetInfo& info, QString* error)
{
    // A file that would be refused on loading is not worth writing: say so now.
    if (auto why = core::validate(s)) {
        if (error) *error = QStringLiteral("%1 was NOT saved: %2").arg(path, qs(*why));
        return false;
    }
    return writeFileAtomically(path, presetToJson(s, info), error);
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

QStringList builtInPresets()
{
    // Menu order: the default first, then the paper's cases, then the paper-like variants.
    return {
        QStringLiteral(":/presets/pendubot-paper-k1-0.01.json"),
        QStringLiteral(":/presets/pendubot-paper-k1-5.json"),
        QStringLiteral(":/presets/pendubot-paper-like-k1-0.01.json"),
        QStringLiteral(":/presets/pendubot-paper-like-k1-5.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-k1-0.01.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-k1-5.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-like-k1-0.01.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-like-k1-5.json"),
    };
}

QString defaultPresetPath()
{
    return QStringLiteral(":/presets/pendubot-paper-k1-0.01.json");
}

}  // namespace hsmc::io
