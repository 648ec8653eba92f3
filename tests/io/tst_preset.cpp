// Presets (ui/io/Preset.h): the built-in files against SPEC §5 (values typed in here, not read
// from the code), exact round trips, field-named refusals, 64-bit seeds and atomic saving.
#include "Preset.h"
#include "ScenarioCompare.h"
#include "TestFiles.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <variant>
#include <vector>

using namespace hsmc;
using namespace hsmc::io;
using core::MismatchTerm;
using core::Scenario;

Q_DECLARE_METATYPE(core::Scenario)

namespace {

using Values = std::vector<double>;

using hsmc::test::readAll;
using hsmc::test::writeAll;

// ---- editing a JSON document by a path such as "hrfsmc.fuzzy.peaks[3]" ---------------------
using Step = std::variant<QString, int>;

std::vector<Step> parsePath(const QString& path)
{
    std::vector<Step> steps;
    static const QRegularExpression part(QStringLiteral(R"(([^.\[\]]+)|\[(\d+)\])"));
    for (auto it = part.globalMatch(path); it.hasNext();) {
        const auto m = it.next();
        if (m.capturedLength(1))
            steps.emplace_back(m.captured(1));
        else
            steps.emplace_back(m.captured(2).toInt());
    }
    return steps;
}

// Undefined as the value removes the field (or array element).
QJsonValue edit(const QJsonValue& node, const std::vector<Step>& steps, std::size_t at, const QJsonValue& value)
{
    const bool last = at + 1 == steps.size();
    if (const auto* key = std::get_if<QString>(&steps[at])) {
        QJsonObject o = node.toObject();
        if (last && value.isUndefined())
            o.remove(*key);
        else
            o.insert(*key, last ? value : edit(o.value(*key), steps, at + 1, value));
        return o;
    }
    const int i = std::get<int>(steps[at]);
    QJsonArray a = node.toArray();
    if (last && value.isUndefined())
        a.removeAt(i);
    else
        a.replace(i, last ? value : edit(a.at(i), steps, at + 1, value));
    return a;
}

QByteArray edited(const QByteArray& json, const QString& path, const QJsonValue& value)
{
    const QJsonValue root = QJsonDocument::fromJson(json).object();
    return QJsonDocument(edit(root, parsePath(path), 0, value).toObject()).toJson();
}

QJsonArray array(const Values& v)
{
    QJsonArray a;
    for (double x : v) a.append(x);
    return a;
}

const QJsonValue kRemove(QJsonValue::Undefined);

}  // namespace

class TestPreset : public QObject {
    Q_OBJECT

private slots:
    void builtInPresetsMatchSpec_data();
    void builtInPresetsMatchSpec();
    void builtInListIsCompleteAndDefaultFirst();
    void roundTripIsExact_data();
    void roundTripIsExact();
    void negativeZeroLoadsAsZero();
    void seedRoundTrip_data();
    void seedRoundTrip();
    void handWrittenSeeds_data();
    void handWrittenSeeds();
    void refusesWithTheFieldNamed_data();
    void refusesWithTheFieldNamed();
    void missingFileIsRefused();
    void failedSaveLeavesOldFile_data();
    void failedSaveLeavesOldFile();
    void saveReplacesOldFile();
    void nameAndDescriptionSurvive();
};

// ---- built-in presets -------------------------------------------------------------------

void TestPreset::builtInPresetsMatchSpec_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("plant");
    QTest::addColumn<double>("k1");
    QTest::addColumn<int>("mismatch");
    QTest::addColumn<double>("sScale");

    const char* pendubot = "pendubot";
    const char* cart = "cart-double-pendulum";
    const int sgn = static_cast<int>(MismatchTerm::Sgn);
    const int none = static_cast<int>(MismatchTerm::None);
    // SPEC §5 cases; "paper-like" = SPEC §3/§7: mismatch term none, S_scale = 0.001.
    QTest::newRow("pendubot, paper, k1 = 0.01")
        << ":/presets/pendubot-paper-k1-0.01.json" << pendubot << 0.01 << sgn << 1.0;
    QTest::newRow("pendubot, paper, k1 = 5") << ":/presets/pendubot-paper-k1-5.json" << pendubot << 5.0 << sgn << 1.0;
    QTest::newRow("pendubot, paper-like, k1 = 0.01")
        << ":/presets/pendubot-paper-like-k1-0.01.json" << pendubot << 0.01 << none << 0.001;
    QTest::newRow("pendubot, paper-like, k1 = 5")
        << ":/presets/pendubot-paper-like-k1-5.json" << pendubot << 5.0 << none << 0.001;
    QTest::newRow("cart, paper, k1 = 0.01")
        << ":/presets/cart-double-pendulum-paper-k1-0.01.json" << cart << 0.01 << sgn << 1.0;
    QTest::newRow("cart, paper, k1 = 5") << ":/presets/cart-double-pendulum-paper-k1-5.json" << cart << 5.0 << sgn
                                         << 1.0;
    QTest::newRow("cart, paper-like, k1 = 0.01")
        << ":/presets/cart-double-pendulum-paper-like-k1-0.01.json" << cart << 0.01 << none << 0.001;
    QTest::newRow("cart, paper-like, k1 = 5")
        << ":/presets/cart-double-pendulum-paper-like-k1-5.json" << cart << 5.0 << none << 0.001;
}

void TestPreset::builtInPresetsMatchSpec()
{
    QFETCH(QString, path);
    QFETCH(QString, plant);
    QFETCH(double, k1);
    QFETCH(int, mismatch);
    QFETCH(double, sScale);

    const auto r = loadPreset(path);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const Scenario& s = *r.scenario;
    QVERIFY2(!core::validate(s), core::validate(s).value_or("").c_str());
    QCOMPARE(QString::fromStdString(s.plant), plant);
    QVERIFY(s.plantParams.empty());  // the paper's physical parameters, no overrides

    // SPEC §5.1 / §5.2, typed from the text.
    const bool pendubot = plant == QLatin1String("pendubot");
    const int n = pendubot ? 2 : 3;
    const Values c = pendubot ? Values{5.807, 7.346} : Values{7.317, 3.876, 1.956};
    const Values lambda = pendubot ? Values{1.826} : Values{0.819, 0.317};
    const double k = pendubot ? 3.687 : 3.502;
    const double eta = pendubot ? 1.427 : 8.691;
    const Values x0 = pendubot ? Values{0.1, 0.1, -0.1, -0.2} : Values{-0.1, 0, 0.1, 0, 0.1, 0};
    const double duration = pendubot ? 5.0 : 6.0;
    const Values peaks{-1, -0.667, -0.333, 0, 0.333, 0.667, 1};
    const Values centres{1, 0.667, 0.333, 0, 0.333, 0.667, 1};

    for (int j = 0; j < core::kMaxStates; ++j) QCOMPARE(s.x0[j], j < 2 * n ? x0[j] : 0.0);
    QCOMPARE(s.duration, duration);
    for (const auto* p : {&s.lanes[0].params, &s.lanes[1].params}) {
        QCOMPARE(p->n, n);
        for (int i = 0; i < n; ++i) {
            QCOMPARE(p->c[i], c[i]);
            QCOMPARE(p->dbar[i], 0.2);
        }
        for (int i = 0; i + 1 < n; ++i) QCOMPARE(p->lambda[i], lambda[i]);
        QCOMPARE(p->k, k);
        QCOMPARE(p->eta, eta);
        QCOMPARE(static_cast<int>(p->mismatch), mismatch);
        QCOMPARE(p->sScale, sScale);
        for (int j = 0; j < 7; ++j) {
            QCOMPARE(p->fuzzy.peaks[j], peaks[j]);
            QCOMPARE(p->fuzzy.centres[j], centres[j]);
        }
    }
    QCOMPARE(s.lanes[1].params.fuzzy.k1, k1);
    // SPEC §6: Ts = 1 ms, 4 RK4 substeps, d_i = 0.1 (2r − 1), seed 1.
    QCOMPARE(s.sim.ts, 0.001);
    QCOMPARE(s.sim.substeps, 4);
    QCOMPARE(s.sim.integrator, core::Integrator::Rk4);
    QVERIFY(s.sim.disturbance);
    QCOMPARE(s.sim.amplitude, 0.1);
    QCOMPARE(s.sim.seed, std::uint64_t{1});

    // The file itself lists every physical parameter with SPEC's value.
    const QJsonObject params =
        QJsonDocument::fromJson(readAll(path)).object().value("plant").toObject().value("parameters").toObject();
    const QList<QPair<QString, double>> spec =
        pendubot ? QList<QPair<QString, double>>{{"theta1", 0.0308}, {"theta2", 0.0106}, {"theta3", 0.0095},
                                                 {"theta4", 0.2086}, {"theta5", 0.0630}, {"g", 9.81}}
                 : QList<QPair<QString, double>>{{"M", 1.0},  {"m1", 1.0}, {"m2", 1.0},
                                                 {"l1", 0.1}, {"l2", 0.1}, {"g", 9.81}};
    QCOMPARE(params.size(), spec.size());
    for (const auto& [name, value] : spec) QCOMPARE(params.value(name).toDouble(-1.0), value);

    QVERIFY(!presetInfoFromFile(path).name.isEmpty());
    QVERIFY(!presetInfoFromFile(path).description.isEmpty());
}

void TestPreset::builtInListIsCompleteAndDefaultFirst()
{
    const QStringList list = builtInPresets();
    QCOMPARE(list.size(), 8);
    QCOMPARE(list.first(), defaultPresetPath());
    QCOMPARE(defaultPresetPath(), QStringLiteral(":/presets/pendubot-paper-k1-0.01.json"));
    // Every compiled-in JSON file is listed, and every listed one exists.
    QStringList compiled;
    for (const QString& f : QDir(":/presets").entryList({"*.json"}, QDir::Files)) compiled << ":/presets/" + f;
    QStringList sorted = list;
    sorted.sort();
    compiled.sort();
    QCOMPARE(sorted, compiled);
    // The default is the paper's Pendubot case with k1 = 0.01.
    const auto r = loadPreset(defaultPresetPath());
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(test::firstDifference(*r.scenario, Scenario::paper("pendubot", 0.01)), QString());
}

// ---- round trip -------------------------------------------------------------------------

void TestPreset::roundTripIsExact_data()
{
    QTest::addColumn<Scenario>("scenario");

    QTest::newRow("pendubot paper") << Scenario::paper("pendubot", 0.01);
    QTest::newRow("cart paper k1 = 5") << Scenario::paper("cart-double-pendulum", 5.0);

    // Values whose shortest decimal form is long, tiny, huge or signed zero.
    Scenario awkward = Scenario::paper("pendubot", 0.1 + 0.2);
    awkward.x0 = {1.0 / 3.0, 1e-320, std::nextafter(0.1, 1.0), -5e-324};
    awkward.duration = 2.0 / 3.0 * 10.0;
    awkward.lanes[0].params.c = {std::sqrt(2.0), std::numbers::pi, 0};
    awkward.lanes[0].params.lambda = {-1e-300, 0};
    awkward.lanes[0].params.k = 0.0;
    awkward.lanes[0].params.eta = 1.7976931348623157e308;
    awkward.lanes[0].params.dbar = {0.0, 4.9406564584124654e-324, 0};
    awkward.lanes[1].params.fuzzy.peaks = {-1e300, -0.5, -1e-17, 0.0, 1e-17, 0.5, 1e300};
    // (Centres are ≥ 0: core::validate refuses negative ones.)
    awkward.lanes[1].params.fuzzy.centres = {1e-300, 9007199254740993.0, 1e22, 123456789012345678.0, 2.5, 0.1, 1e-310};
    awkward.lanes[1].params.sScale = 0.001;
    awkward.lanes[1].params.mismatch = MismatchTerm::Sat;
    awkward.lanes[1].params.singularThreshold = 1e-9;
    awkward.sim.ts = 1.0 / 3000.0;
    awkward.sim.absTol = 1.0000000000000002e-15;  // the smallest tolerance accepted, plus one ulp
    awkward.sim.relTol = 1e-14;
    awkward.sim.amplitude = 0.30000000000000004;
    awkward.sim.divergenceLimit = 12345.678901234567;
    QTest::newRow("awkward doubles") << awkward;

    Scenario tuned = Scenario::paper("cart-double-pendulum", 0.5);
    tuned.plantParams = {{"M", 2.5}, {"m2", 0.75}, {"l1", 0.12}, {"g", 9.80665}};
    tuned.x0 = {0.05, -0.01, 0.2, 0.0, -0.3, 0.125};
    tuned.lanes[0].params.mismatch = MismatchTerm::None;
    tuned.lanes[1].params.mismatch = MismatchTerm::Sat;
    tuned.sim.integrator = core::Integrator::Controlled;
    tuned.sim.absTol = 1e-8;
    tuned.sim.relTol = 1e-6;
    tuned.sim.substeps = 10;
    tuned.sim.disturbance = false;
    tuned.sim.amplitude = 0.0;
    tuned.sim.seed = 0;
    QTest::newRow("plant overrides, controlled stepper, no disturbance") << tuned;

    Scenario big = Scenario::paper("pendubot");
    big.sim.seed = std::numeric_limits<std::uint64_t>::max();
    QTest::newRow("largest seed") << big;
}

void TestPreset::roundTripIsExact()
{
    QFETCH(Scenario, scenario);
    QVERIFY2(!core::validate(scenario), core::validate(scenario).value_or("").c_str());

    const QByteArray json = presetToJson(scenario);
    const auto r = presetFromJson(json);
    QVERIFY2(r.ok(), qPrintable(r.error + "\n" + json));
    QCOMPARE(test::firstDifference(*r.scenario, scenario), QString());
    // Writing again gives the same bytes: the text is a function of the scenario.
    QCOMPARE(presetToJson(*r.scenario), json);

    // Through a file too.
    QTemporaryDir dir;
    const QString path = dir.filePath("tuning.json");
    QString error;
    QVERIFY2(savePreset(path, scenario, &error), qPrintable(error));
    QCOMPARE(readAll(path), json);
    const auto fromFile = loadPreset(path);
    QVERIFY2(fromFile.ok(), qPrintable(fromFile.error));
    QCOMPARE(test::firstDifference(*fromFile.scenario, scenario), QString());

    // And through QJsonDocument's own writer (a user's tool may rewrite the file): Qt 6 writes
    // doubles with shortest round-trip precision, so nothing is lost there either.
    const QByteArray rewritten = QJsonDocument::fromJson(json).toJson(QJsonDocument::Compact);
    const auto again = presetFromJson(rewritten);
    QVERIFY2(again.ok(), qPrintable(again.error));
    QCOMPARE(test::firstDifference(*again.scenario, scenario), QString());
}

void TestPreset::negativeZeroLoadsAsZero()
{
    // The one double that does not come back bit for bit: Qt's JSON reader stores every integral
    // number as an integer, so "-0.0" reads as +0 (documented in the README). The file still says
    // -0.0, so another reader (Python's json) sees the sign; and a run does not depend on it.
    Scenario s = Scenario::paper("pendubot");
    s.x0[1] = -0.0;
    const QByteArray json = presetToJson(s);
    QVERIFY(json.contains("[0.1, -0.0, -0.1, -0.2]"));
    const auto r = presetFromJson(json);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.scenario->x0[1], 0.0);
    s.x0[1] = 0.0;
    QCOMPARE(test::firstDifference(*r.scenario, s), QString());
}

// ---- seeds ------------------------------------------------------------------------------

void TestPreset::seedRoundTrip_data()
{
    QTest::addColumn<quint64>("seed");
    QTest::addColumn<bool>("asString");
    QTest::newRow("0") << quint64(0) << false;
    QTest::newRow("1") << quint64(1) << false;
    QTest::newRow("2^32 + 1") << quint64(4294967297ULL) << false;
    QTest::newRow("2^53 (largest exact JSON number)") << quint64(9007199254740992ULL) << false;
    QTest::newRow("2^53 + 1") << quint64(9007199254740993ULL) << true;
    QTest::newRow("2^63 + 12345") << quint64(9223372036854788153ULL) << true;
    QTest::newRow("2^64 - 1") << quint64(18446744073709551615ULL) << true;
}

void TestPreset::seedRoundTrip()
{
    QFETCH(quint64, seed);
    QFETCH(bool, asString);
    Scenario s = Scenario::paper("pendubot");
    s.sim.seed = seed;
    const QByteArray json = presetToJson(s);
    const QJsonValue stored =
        QJsonDocument::fromJson(json).object()["simulation"].toObject()["disturbance"].toObject()["seed"];
    QCOMPARE(stored.isString(), asString);
    if (asString) QCOMPARE(stored.toString(), QString::number(seed));
    const auto r = presetFromJson(json);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(quint64(r.scenario->sim.seed), seed);
}

void TestPreset::handWrittenSeeds_data()
{
    QTest::addColumn<QJsonValue>("seed");
    QTest::addColumn<bool>("accepted");
    QTest::addColumn<quint64>("expected");
    QTest::newRow("small number") << QJsonValue(42) << true << quint64(42);
    QTest::newRow("small number as string") << QJsonValue("42") << true << quint64(42);
    QTest::newRow("2^64 - 1 as string") << QJsonValue("18446744073709551615") << true
                                        << quint64(18446744073709551615ULL);
    QTest::newRow("2^53 + 1 as a number (inexact)") << QJsonValue(qint64(9007199254740993LL)) << false << quint64(0);
    QTest::newRow("1e19 as a number") << QJsonValue(1e19) << false << quint64(0);
    QTest::newRow("negative") << QJsonValue(-1) << false << quint64(0);
    QTest::newRow("fraction") << QJsonValue(1.5) << false << quint64(0);
    QTest::newRow("2^64 as string (overflow)") << QJsonValue("18446744073709551616") << false << quint64(0);
    QTest::newRow("negative string") << QJsonValue("-1") << false << quint64(0);
    QTest::newRow("not digits") << QJsonValue("12a") << false << quint64(0);
    QTest::newRow("empty string") << QJsonValue("") << false << quint64(0);
    QTest::newRow("boolean") << QJsonValue(true) << false << quint64(0);
}

void TestPreset::handWrittenSeeds()
{
    QFETCH(QJsonValue, seed);
    QFETCH(bool, accepted);
    QFETCH(quint64, expected);
    const QByteArray json = edited(presetToJson(Scenario::paper("pendubot")), "simulation.disturbance.seed", seed);
    const auto r = presetFromJson(json);
    QCOMPARE(r.ok(), accepted);
    if (accepted)
        QCOMPARE(quint64(r.scenario->sim.seed), expected);
    else
        QVERIFY2(r.error.startsWith("simulation.disturbance.seed: "), qPrintable(r.error));
    // A number too large to be exact says how to write it instead.
    if (QByteArray(QTest::currentDataTag()).contains("as a number"))
        QVERIFY2(r.error.contains("decimal string"), qPrintable(r.error));
}

// ---- refusals ---------------------------------------------------------------------------

void TestPreset::refusesWithTheFieldNamed_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");  // a substring of the message, naming the field

    const QByteArray base = presetToJson(Scenario::paper("pendubot"));
    const QByteArray cart = presetToJson(Scenario::paper("cart-double-pendulum"));
    auto row = [](const char* name, const QByteArray& json, const char* expected) {
        QTest::newRow(name) << json << QString::fromUtf8(expected);
    };

    // Not a preset at all.
    row("not JSON", "hello", "not JSON: ");
    row("not JSON gives offset and line", "{\n  \"schema_version\": 1,,\n}", "at offset ");
    row("not JSON gives the line", "{\n  \"schema_version\": 1,,\n}", "(line 2, column ");
    row("truncated", base.left(base.size() / 2), "not JSON: ");
    row("empty file", "", "not JSON: ");
    row("top level is an array", "[1, 2]", "top level must be a JSON object");
    // Schema version.
    row("newer schema", edited(base, "schema_version", 2),
        "schema_version 2 is newer than this HSMC Lab understands (1)");
    row("newer schema with new fields", edited(edited(base, "schema_version", 7), "future", true),
        "schema_version 7 is newer");
    row("schema version missing", edited(base, "schema_version", kRemove), "schema_version: missing");
    row("schema version a string", edited(base, "schema_version", "1"), "schema_version: must be a whole number");
    row("schema version 0", edited(base, "schema_version", 0), "schema_version: must be");
    // Unknown fields, at every level.
    row("unknown top-level field", edited(base, "colour", "red"), "unknown field 'colour'");
    row("unknown controller field", edited(base, "hrsmc.gain", 3), "unknown field 'hrsmc.gain'");
    row("unknown fuzzy field", edited(base, "hrfsmc.fuzzy.width", 1), "unknown field 'hrfsmc.fuzzy.width'");
    row("unknown simulation field", edited(base, "simulation.dt", 1), "unknown field 'simulation.dt'");
    row("unknown disturbance field", edited(base, "simulation.disturbance.kind", "gauss"),
        "unknown field 'simulation.disturbance.kind'");
    row("unknown plant parameter", edited(base, "plant.parameters.theta9", 1),
        "unknown field 'plant.parameters.theta9'");
    row("cart parameter on a Pendubot", edited(base, "plant.parameters.m1", 1), "unknown field 'plant.parameters.m1'");
    // Plant.
    row("unknown plant", edited(base, "plant.id", "acrobot"), "plant.id: unknown plant \"acrobot\"");
    row("plant missing", edited(base, "plant", kRemove), "plant: missing");
    row("plant id a number", edited(base, "plant.id", 3), "plant.id: must be a string");
    row("plant parameter missing", edited(base, "plant.parameters.theta3", kRemove),
        "plant.parameters.theta3: missing");
    row("plant parameter negative", edited(base, "plant.parameters.theta1", -0.03),
        "plant.parameters.theta1: must be a number > 0");
    row("plant parameter a string", edited(base, "plant.parameters.g", "9.81"),
        "plant.parameters.g: must be a number > 0");
    row("plant inertia not positive definite", edited(base, "plant.parameters.theta3", 0.1), "plant.parameters: ");
    // Initial state and duration.
    row("x0 too short", edited(base, "x0", array({0.1, 0.1, -0.1})), "x0: the Pendubot needs 4 values, got 3");
    row("x0 too long for the cart", edited(cart, "x0", array({0, 0, 0, 0})),
        "x0: the Cart double inverted pendulum needs 6 values, got 4");
    row("x0 entry not a number", edited(base, "x0[2]", "zero"), "x0[2]: must be a number");
    row("x0 not an array", edited(base, "x0", 0.1), "x0: must be an array");
    row("duration zero", edited(base, "duration", 0), "duration: must be a number > 0");
    row("duration missing", edited(base, "duration", kRemove), "duration: missing");
    // Controllers.
    row("hrsmc missing", edited(base, "hrsmc", kRemove), "hrsmc: missing");
    row("hrfsmc not an object", edited(base, "hrfsmc", QJsonArray{}), "hrfsmc: must be an object");
    row("slope zero", edited(base, "hrsmc.c[1]", 0), "hrsmc.c[1]: must be a number > 0");
    row("slopes, wrong count", edited(base, "hrsmc.c", array({1, 2, 3})), "hrsmc.c: the Pendubot has 2 subsystems");
    row("lambda zero", edited(base, "hrfsmc.lambda[0]", 0), "hrfsmc.lambda[0]: must be a non-zero number");
    row("lambda, wrong count", edited(cart, "hrsmc.lambda", array({0.8})), "hrsmc.lambda: ");
    row("k negative", edited(base, "hrsmc.k", -1), "hrsmc.k: must be a number ≥ 0");
    row("eta a string", edited(base, "hrsmc.eta", "fast"), "hrsmc.eta: must be a number ≥ 0, got the string \"fast\"");
    row("eta null", edited(base, "hrfsmc.eta", QJsonValue::Null), "hrfsmc.eta: must be a number ≥ 0, got null");
    row("dbar negative", edited(base, "hrfsmc.dbar[0]", -0.1), "hrfsmc.dbar[0]: must be a number ≥ 0");
    row("mismatch unknown", edited(base, "hrsmc.mismatch", "soft"),
        "hrsmc.mismatch: must be \"sgn\", \"sat\" or \"none\"");
    row("s_scale zero", edited(base, "hrfsmc.s_scale", 0), "hrfsmc.s_scale: must be a number > 0");
    row("singular threshold negative", edited(base, "hrsmc.singular_threshold", -1),
        "hrsmc.singular_threshold: must be a number > 0");
    // The fuzzy block.
    row("fuzzy missing", edited(base, "hrfsmc.fuzzy", kRemove), "hrfsmc.fuzzy: missing");
    row("k1 zero", edited(base, "hrfsmc.fuzzy.k1", 0), "hrfsmc.fuzzy.k1: must be a number > 0");
    row("peaks not increasing", edited(base, "hrfsmc.fuzzy.peaks[3]", -0.5),
        "hrfsmc.fuzzy.peaks[3]: must be greater than peaks[2]");
    row("peaks equal", edited(base, "hrfsmc.fuzzy.peaks[6]", 0.667),
        "hrfsmc.fuzzy.peaks[6]: must be greater than peaks[5]");
    row("peaks, six of seven", edited(base, "hrfsmc.fuzzy.peaks[6]", kRemove),
        "hrfsmc.fuzzy.peaks: needs 7 values (one per fuzzy set A..G), got 6");
    row("centre null", edited(base, "hrfsmc.fuzzy.centres[0]", QJsonValue::Null),
        "hrfsmc.fuzzy.centres[0]: must be a number");
    // Simulation.
    row("simulation missing", edited(base, "simulation", kRemove), "simulation: missing");
    row("ts zero", edited(base, "simulation.ts", 0), "simulation.ts: must be a number > 0");
    row("ts negative", edited(base, "simulation.ts", -0.001), "simulation.ts: must be a number > 0");
    row("ts above 1 s", edited(base, "simulation.ts", 2), "simulation.ts: must be a number > 0 and at most 1");
    row("substeps fractional", edited(base, "simulation.substeps", 2.5), "simulation.substeps: must be a whole number");
    row("substeps zero", edited(base, "simulation.substeps", 0), "simulation.substeps: must be a whole number from 1");
    row("integrator unknown", edited(base, "simulation.integrator", "euler"),
        "simulation.integrator: must be \"rk4\" or");
    row("abs_tol zero", edited(base, "simulation.abs_tol", 0), "simulation.abs_tol: must be a number from 1e-15 to 1");
    row("rel_tol missing", edited(base, "simulation.rel_tol", kRemove), "simulation.rel_tol: missing");
    row("divergence limit zero", edited(base, "simulation.divergence_limit", 0),
        "simulation.divergence_limit: must be a number > 0");
    row("disturbance on a string", edited(base, "simulation.disturbance.on", "yes"),
        "simulation.disturbance.on: must be true or false");
    row("amplitude negative", edited(base, "simulation.disturbance.amplitude", -0.1),
        "simulation.disturbance.amplitude: must be a number ≥ 0");
    row("seed missing", edited(base, "simulation.disturbance.seed", kRemove), "simulation.disturbance.seed: missing");
    // Words for people.
    row("name a number", edited(base, "name", 5), "name: must be a string");
    row("description an object", edited(base, "description", QJsonObject{}), "description: must be a string");
}

void TestPreset::refusesWithTheFieldNamed()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    const auto r = presetFromJson(json);
    QVERIFY2(!r.ok(), "the preset was accepted");
    QVERIFY(!r.scenario.has_value());
    QVERIFY2(r.error.contains(expected),
             qPrintable(QStringLiteral("message: %1\nexpected: %2").arg(r.error, expected)));

    // Loading is pure: a scenario loaded before is whatever the caller holds, and the same
    // input is refused the same way again.
    QCOMPARE(presetFromJson(json).error, r.error);
}

void TestPreset::missingFileIsRefused()
{
    QTemporaryDir dir;
    const auto r = loadPreset(dir.filePath("nope.json"));
    QVERIFY(!r.ok());
    QVERIFY2(r.error.contains("nope.json"), qPrintable(r.error));
}

// ---- saving -----------------------------------------------------------------------------

void TestPreset::failedSaveLeavesOldFile_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("parent is a file") << "parent-is-file";
    QTest::newRow("no room for the temporary file's name") << "long-name";
    QTest::newRow("read-only directory") << "read-only";
    QTest::newRow("target is a directory") << "directory";
    QTest::newRow("invalid scenario") << "invalid";
}

void TestPreset::failedSaveLeavesOldFile()
{
    QFETCH(QString, kind);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QByteArray old = "{ \"the old file\": true }\n";
    Scenario s = Scenario::paper("pendubot");

    QString target;     // where the save goes
    QString untouched;  // the file that must keep its bytes
    if (kind == "parent-is-file") {
        untouched = dir.filePath("notes.txt");
        target = untouched + "/preset.json";
    } else if (kind == "long-name") {
        // A 250-byte name is legal, but QSaveFile's temporary "<name>.XXXXXX" beside it is
        // longer than NAME_MAX (255), so the save fails before touching the target.
        untouched = dir.filePath(QString(245, 'p') + ".json");
        target = untouched;
    } else if (kind == "read-only") {
        QVERIFY(QDir(dir.path()).mkpath("ro"));
        untouched = dir.filePath("ro/preset.json");
        target = untouched;
    } else if (kind == "directory") {
        QVERIFY(QDir(dir.path()).mkpath("folder.json"));
        untouched = dir.filePath("beside.json");
        target = dir.filePath("folder.json");
    } else {
        untouched = dir.filePath("preset.json");
        target = untouched;
        s.lanes[0].params.c[0] = -1.0;
    }
    QVERIFY(writeAll(untouched, old));
    if (kind == "read-only") {
        QVERIFY(QFile::setPermissions(dir.filePath("ro"), QFile::ReadOwner | QFile::ExeOwner));
        // root ignores permissions: then this case cannot fail and says so.
        QFile probe(dir.filePath("ro/probe"));
        if (probe.open(QIODevice::WriteOnly)) {
            probe.remove();
            QFile::setPermissions(dir.filePath("ro"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
            QSKIP("running with permission to write anywhere (root): see the long-name case");
        }
    }

    QString error;
    const bool saved = savePreset(target, s, &error);
    if (kind == "read-only")
        QFile::setPermissions(dir.filePath("ro"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    QVERIFY2(!saved, "the save reported success");
    QVERIFY(!error.isEmpty());
    if (kind == "invalid")
        QVERIFY2(error.contains("c1"), qPrintable(error));
    else
        QVERIFY2(error.contains(QFileInfo(target).fileName().left(20)), qPrintable(error));  // says which file
    QCOMPARE(readAll(untouched), old);
    // No temporary file is left behind beside the old one.
    QCOMPARE(QDir(QFileInfo(untouched).path()).entryList(QDir::Files | QDir::NoDotAndDotDot).size(), 1);
}

void TestPreset::saveReplacesOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("preset.json");
    QVERIFY(writeAll(path, "old"));
    const Scenario s = Scenario::paper("cart-double-pendulum", 5.0);
    QString error;
    QVERIFY2(savePreset(path, s, &error), qPrintable(error));
    QCOMPARE(readAll(path), presetToJson(s));
}

void TestPreset::nameAndDescriptionSurvive()
{
    const PresetInfo info{QStringLiteral("Läuft \"gut\" — k1 = 5"),
                          QStringLiteral("Two lines:\nsecond\twith a tab and a \\ backslash \x01")};
    const Scenario s = Scenario::paper("pendubot", 5.0);
    const QByteArray json = presetToJson(s, info);
    QVERIFY(QJsonDocument::fromJson(json).isObject());
    const PresetInfo back = presetInfo(json);
    QCOMPARE(back.name, info.name);
    QCOMPARE(back.description, info.description);
    const auto r = presetFromJson(json);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(test::firstDifference(*r.scenario, s), QString());
    // Without words the fields are left out.
    QVERIFY(!presetToJson(s).contains("\"name\""));
}

QTEST_APPLESS_MAIN(TestPreset)
#include "tst_preset.moc"
