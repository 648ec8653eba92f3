// SPDX-License-Identifier: MIT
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

// A literal with its NUL bytes kept (QByteArray(const char*) stops at the first).
template <std::size_t N>
QByteArray withNul(const char (&text)[N])
{
    return QByteArray(text, static_cast<qsizetype>(N - 1));
}

}  // namespace

class TestPreset : public QObject {
    Q_OBJECT

private slots:
    void builtInPresetsMatchSpec_data();
    void builtInPresetsMatchSpec();
    void builtInListIsCompleteAndDefaultFirst();
    void tripleDefaultPresetIsTheDefaultCase();
    void roundTripIsExact_data();
    void roundTripIsExact();
    void negativeZeroLoadsAsZero();
    void seedRoundTrip_data();
    void seedRoundTrip();
    void handWrittenSeeds_data();
    void handWrittenSeeds();
    void refusesWithTheFieldNamed_data();
    void refusesWithTheFieldNamed();
    void anIdealPresetMayPlotTheMismatch();
    void missingFileIsRefused();
    void failedSaveLeavesOldFile_data();
    void failedSaveLeavesOldFile();
    void saveReplacesOldFile();
    void nameAndDescriptionSurvive();
    void limitsAreTheCoresWords();
    void extremeButValidValuesLoad();
    void schemaOneMigrates_data();
    void schemaOneMigrates();
    void schemaOneRefusalsNameItsFields();
    void lanesRoundTrip();
    void eventsRoundTrip();
    void defaultPresetOfAPlant();
    void idealTruePlantWritesTodaysBytes();
    void realisticPresetsAreThePaperCaseOnARealPlant();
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
    // Words for people cite the lab's help pages, never a file a user does not have.
    QVERIFY2(!presetInfoFromFile(path).description.contains(QLatin1String("SPEC")), qPrintable(path));
}

void TestPreset::tripleDefaultPresetIsTheDefaultCase()
{
    // The cart triple pendulum's preset and the core's default case are two copies of one case
    // (help: cart-triple-pendulum.md): they must agree field by field.
    const QString path = QStringLiteral(":/presets/cart-triple-pendulum-default-k1-0.01.json");
    const auto r = loadPreset(path);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const Scenario& s = *r.scenario;
    QVERIFY2(!core::validate(s), core::validate(s).value_or("").c_str());
    const Scenario paper = Scenario::paper("cart-triple-pendulum", 0.01);
    QCOMPARE(s.plant, std::string("cart-triple-pendulum"));
    QCOMPARE(s.duration, paper.duration);
    for (int j = 0; j < core::kMaxStates; ++j) QCOMPARE(s.x0[j], paper.x0[j]);
    for (std::size_t lane = 0; lane < 2; ++lane) {
        const auto& p = s.lanes[lane].params;
        const auto& q = paper.lanes[lane].params;
        QCOMPARE(p.n, 4);
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(p.c[i], q.c[i]);
            QCOMPARE(p.dbar[i], q.dbar[i]);
        }
        for (int i = 0; i < 3; ++i) QCOMPARE(p.lambda[i], q.lambda[i]);
        QCOMPARE(p.k, q.k);
        QCOMPARE(p.eta, q.eta);
        QCOMPARE(p.fuzzy.k1, q.fuzzy.k1);
    }
    QCOMPARE(defaultPresetFor("cart-triple-pendulum"), path);
}

void TestPreset::builtInListIsCompleteAndDefaultFirst()
{
    const QStringList list = builtInPresets();
    QCOMPARE(list.size(), 19);  // 10 of the paper's cases, 3 of the lab's new plants, 6 of the baselines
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
    // The plants the paper does not treat: their preset is the lab's default case, k1 = 0.01.
    for (const char* plant : {"cart-pole", "furuta-pendulum"}) {
        const QString path = QStringLiteral(":/presets/%1-default.json").arg(plant);
        QCOMPARE(defaultPresetFor(plant), path);
        const auto d = loadPreset(path);
        QVERIFY2(d.ok(), qPrintable(d.error));
        QCOMPARE(test::firstDifference(*d.scenario, Scenario::paper(plant, 0.01)), QString());
    }
}

// ---- round trip -------------------------------------------------------------------------

void TestPreset::realisticPresetsAreThePaperCaseOnARealPlant()
{
    // The realistic presets are the paper's case (k1 = 0.01) with a true plant; the values in
    // their descriptions, typed in here.
    for (const char* plant : {"pendubot", "cart-double-pendulum"}) {
        const auto r = loadPreset(QStringLiteral(":/presets/%1-realistic-k1-0.01.json").arg(plant));
        QVERIFY2(r.ok(), qPrintable(r.error));
        Scenario ideal = *r.scenario;
        const core::TruePlant t = ideal.truePlant;
        ideal.truePlant = {};
        QCOMPARE(test::firstDifference(ideal, Scenario::paper(plant, 0.01)), QString());
        QCOMPARE(t.actuationDelay, 1);
        QCOMPARE(t.lag, 0.002);
        QVERIFY(t.measurement == core::Measurement::Quantised);
        QCOMPARE(t.countsPerRev, 16384.0);
        if (QByteArray(plant) == "pendubot") {
            QCOMPARE(t.error, (std::map<std::string, double>{{"theta2", 0.1}, {"theta3", 0.1}, {"theta5", 0.1}}));
            QCOMPARE(t.uMax, 5.0);
        } else {
            QCOMPARE(t.error, (std::map<std::string, double>{{"l1", 0.1}, {"l2", 0.1}, {"m1", 0.1}, {"m2", 0.1}}));
            QCOMPARE(t.uMax, 50.0);
            QCOMPARE(t.friction.viscous[2], 0.5);
            QCOMPARE(t.friction.coulomb[2], 0.2);
            QCOMPARE(t.countsPerMetre, 100000.0);
        }
    }
}

void TestPreset::idealTruePlantWritesTodaysBytes()
{
    // A preset of an ideal plant has no "true_plant" field: the file is the one written before the
    // field existed (the built-in presets are such files, committed before it).
    for (const QString& path : builtInPresets()) {
        const auto r = loadPreset(path);
        QVERIFY2(r.ok(), qPrintable(r.error));
        const bool realistic = path.contains("realistic");
        QCOMPARE(r.scenario->truePlant.ideal(), !realistic);
        QCOMPARE(presetToJson(*r.scenario, r.info).contains("true_plant"), realistic);
        QCOMPARE(presetToJson(*r.scenario, r.info), readAll(path));
    }
    // A hand-written true plant may give only what it changes; the rest is off.
    const QByteArray json =
        edited(presetToJson(Scenario::paper("pendubot")), "true_plant", QJsonObject{{"u_max", 1.5}});
    const auto r = presetFromJson(json);
    QVERIFY2(r.ok(), qPrintable(r.error));
    core::TruePlant expected;
    expected.uMax = 1.5;
    QVERIFY(r.scenario->truePlant == expected);
}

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

    // The true plant: parameter errors, every actuator and sensor setting.
    Scenario real = Scenario::paper("pendubot");
    real.truePlant.error = {{"theta1", 0.1}, {"g", -1.0 / 3.0}};
    real.truePlant.friction.viscous = {1e-3, 2e-3, 0.0};
    real.truePlant.friction.coulomb = {0.0, 5e-3, 0.0};
    real.truePlant.friction.smoothing = 0.02;
    real.truePlant.uMax = 2.5;
    real.truePlant.actuationDelay = 1;
    real.truePlant.lag = 0.004;
    real.truePlant.measurementDelay = 2;
    real.truePlant.measurement = core::Measurement::Noise;
    real.truePlant.noiseSigma = {1e-4, 1e-2, 1e-4, 1e-2, 0.0, 0.0};
    QTest::newRow("true plant, noise") << real;
    Scenario encoders = Scenario::paper("cart-double-pendulum");
    encoders.truePlant.error = {{"m1", 0.2}, {"l2", -0.05}};
    encoders.truePlant.measurement = core::Measurement::Quantised;
    encoders.truePlant.countsPerRev = 2048;
    encoders.truePlant.countsPerMetre = 25000;
    encoders.truePlant.friction.viscous = {0.0, 0.0, 0.5};
    QTest::newRow("true plant, encoders") << encoders;

    // The baselines' gains, each on its own lane (only there are they written).
    Scenario baselines = Scenario::paper("cart-double-pendulum");
    baselines.lanes.resize(3, baselines.lanes[0]);
    baselines.lanes[0].controller = "lqr";
    baselines.lanes[0].params.lqr.q = {0.0, 1.0 / 3.0, 1e-300, 7.5, 100.0, 1e6};
    baselines.lanes[0].params.lqr.r = 0.30000000000000004;
    baselines.lanes[1].controller = "smc";
    baselines.lanes[1].params.smc.a = {1.0, -2.5, 1.0 / 7.0};
    baselines.lanes[1].params.smc.k = 0.0;
    baselines.lanes[1].params.smc.phi = 4.9406564584124654e-324;
    baselines.lanes[2].controller = "super-twisting";
    baselines.lanes[2].params.twisting = {std::sqrt(2.0), 11.000000000000002};
    QTest::newRow("baselines") << baselines;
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
    row("not JSON gives offset and line", "{\n  \"schema_version\": 2,,\n}", "at offset ");
    row("not JSON gives the line", "{\n  \"schema_version\": 2,,\n}", "(line 2, column ");
    row("truncated", base.left(base.size() / 2), "not JSON: ");
    row("empty file", "", "not JSON: ");
    row("top level is an array", "[1, 2]", "top level must be a JSON object");
    // Schema version.
    row("newer schema", edited(base, "schema_version", 3),
        "schema_version 3 is newer than this HSMC Lab understands (2)");
    row("newer schema with new fields", edited(edited(base, "schema_version", 7), "future", true),
        "schema_version 7 is newer");
    row("schema version missing", edited(base, "schema_version", kRemove), "schema_version: missing");
    row("schema version a string", edited(base, "schema_version", "2"), "schema_version: must be a whole number");
    row("schema version 0", edited(base, "schema_version", 0), "schema_version: must be");
    row("a later schema-2 field", edited(base, "signals", QJsonArray{}), "signals: this preset uses a feature");
    // The plot rows (optional): ids of the plant's signal catalogue.
    const auto rows = [](std::initializer_list<QJsonArray> r) {
        QJsonArray a;
        for (const QJsonArray& x : r) a.append(x);
        return a;
    };
    row("plots with an unknown signal", edited(base, "plots", rows({{"x1"}, {"u", "u_wobble"}})),
        "plots[1][1]: unknown signal \"u_wobble\"");
    row("plots with another plant's signal", edited(base, "plots", rows({{"x5"}})),
        "plots[0][0]: unknown signal \"x5\"");
    // What the controller saw, y, exists only for a real plant (u_applied, d_eff and D are recorded
    // always: an ideal plant's are u, d and Σα d).
    row("plots with what a real plant's controller saw and no true plant", edited(base, "plots", rows({{"y1"}})),
        "unknown signal \"y1\"");
    row("plots empty", edited(base, "plots", QJsonArray{}), "plots: must list at least one row");
    row("plots with an empty row", edited(base, "plots", rows({{}})), "plots[0]: must be a non-empty array");
    row("plots with a number", edited(base, "plots", rows({{1}})), "plots[0][0]: must be a signal name");
    row("plots with a repeat", edited(base, "plots", rows({{"u", "u"}})), "plots[0][1]: \"u\" is already in this row");
    row("plots not an array", edited(base, "plots", "u"), "plots: must be an array");
    // The true plant (optional; every field in it optional): types by the reader, values by the core.
    row("true plant unknown field", edited(base, "true_plant", QJsonObject{{"backlash", 1}}),
        "unknown field 'true_plant.backlash'");
    row("true plant error of an unknown parameter",
        edited(base, "true_plant", QJsonObject{{"parameter_errors", QJsonObject{{"m1", 0.1}}}}),
        "true_plant: true plant: unknown parameter 'm1'");
    row("true plant error a string",
        edited(base, "true_plant", QJsonObject{{"parameter_errors", QJsonObject{{"theta1", "10%"}}}}),
        "true_plant.parameter_errors.theta1: must be a number");
    row("true plant indefinite inertia",
        edited(base, "true_plant", QJsonObject{{"parameter_errors", QJsonObject{{"theta3", 1.0}}}}),
        "positive-definite");
    row("true plant friction count",
        edited(base, "true_plant", QJsonObject{{"friction", QJsonObject{{"viscous", QJsonArray{0.1, 0.1, 0.1}}}}}),
        "true_plant.friction.viscous: the Pendubot has 2 joints");
    row("true plant friction negative",
        edited(base, "true_plant", QJsonObject{{"friction", QJsonObject{{"coulomb", QJsonArray{-0.1, 0.0}}}}}),
        "true_plant: friction at joint1");
    row("true plant u_max negative", edited(base, "true_plant", QJsonObject{{"u_max", -1}}), "true_plant: u_max");
    row("true plant delay fraction", edited(base, "true_plant", QJsonObject{{"actuation_delay", 1.5}}),
        "true_plant.actuation_delay: must be a whole number");
    row("true plant delay too long", edited(base, "true_plant", QJsonObject{{"measurement_delay", 5000}}),
        "true_plant: a delay must be 0 to 1000 samples");
    row("true plant measurement", edited(base, "true_plant", QJsonObject{{"measurement", "kalman"}}),
        "true_plant.measurement: must be \"exact\", \"noise\" or \"quantised\"");
    row("true plant noise count", edited(base, "true_plant", QJsonObject{{"noise_sigma", QJsonArray{0.1}}}),
        "true_plant.noise_sigma: the Pendubot has 4 states");
    // Unknown fields, at every level.
    row("unknown top-level field", edited(base, "colour", "red"), "unknown field 'colour'");
    row("schema-1 controller object in schema 2", edited(base, "hrsmc", QJsonObject{}), "unknown field 'hrsmc'");
    row("unknown lane field", edited(base, "lanes[0].gain", 3), "unknown field 'lanes[0].gain'");
    row("unknown fuzzy field", edited(base, "lanes[1].fuzzy.width", 1), "unknown field 'lanes[1].fuzzy.width'");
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
    row("plant parameter negative", edited(base, "plant.parameters.theta1", -0.03), "plant.parameters.theta1: ");
    row("plant parameter a string", edited(base, "plant.parameters.g", "9.81"),
        "plant.parameters.g: must be a number, got the string \"9.81\"");
    row("plant inertia not positive definite", edited(base, "plant.parameters.theta3", 0.1),
        "plant.parameters.theta3: Pendubot parameters need θ1·θ2 > θ3²");
    // Each value alone is fine (with the others at the paper's), together they are not.
    row("plant inertia, two values together",
        edited(edited(base, "plant.parameters.theta1", 0.01), "plant.parameters.theta3", 0.018),
        "plant.parameters: Pendubot parameters need θ1·θ2 > θ3²");
    // Initial state and duration.
    row("x0 too short", edited(base, "x0", array({0.1, 0.1, -0.1})), "x0: the Pendubot needs 4 values, got 3");
    row("x0 too long for the cart", edited(cart, "x0", array({0, 0, 0, 0})),
        "x0: the Cart double inverted pendulum needs 6 values, got 4");
    row("x0 entry not a number", edited(base, "x0[2]", "zero"), "x0[2]: must be a number");
    row("x0 not an array", edited(base, "x0", 0.1), "x0: must be an array");
    row("duration zero", edited(base, "duration", 0), "duration: duration must be a finite number > 0 s, got 0");
    row("duration missing", edited(base, "duration", kRemove), "duration: missing");
    row("duration shorter than Ts", edited(base, "duration", 0.0005),
        "duration: duration (5e-04 s) is shorter than one sample period Ts (0.001 s)");
    // Lanes.
    row("lanes missing", edited(base, "lanes", kRemove), "lanes: missing");
    row("lanes not an array", edited(base, "lanes", QJsonObject{}), "lanes: must be an array");
    row("no lanes", edited(base, "lanes", QJsonArray{}), "lanes: a scenario runs 1 to 4 controllers");
    row("a lane not an object", edited(base, "lanes[1]", 3), "lanes[1]: must be an object");
    row("controller missing", edited(base, "lanes[0].controller", kRemove), "lanes[0].controller: missing");
    row("controller unknown", edited(base, "lanes[1].controller", "pid"),
        "lanes[1].controller: unknown controller \"pid\" (known: hrsmc, hrfsmc, lqr, smc, super-twisting)");
    row("smc phi zero", edited(base, "lanes[0].smc", QJsonObject{{"a", array({1, 0.5})}, {"k", 2}, {"phi", 0}}),
        "lanes[0].smc.phi: smc_phi (SMC boundary-layer width) must be a finite number > 0, got 0");
    row("lqr weights, wrong count", edited(base, "lanes[0].lqr", QJsonObject{{"q", array({1, 2})}, {"r", 1}}),
        "lanes[0].lqr.q");
    row("lqr r zero", edited(base, "lanes[0].lqr", QJsonObject{{"q", array({1, 1, 1, 1})}, {"r", 0}}),
        "lanes[0].lqr.r: lqr_r (LQR input weight) must be a finite number > 0, got 0");
    row("smc a1 not 1", edited(base, "lanes[0].smc", QJsonObject{{"a", array({2, 0.5})}, {"k", 2}, {"phi", 0.1}}),
        "lanes[0].smc.a[0]");
    row("super-twisting unknown key", edited(base, "lanes[0].super_twisting", QJsonObject{{"k3", 1}}),
        "lanes[0].super_twisting");
    row("slope zero", edited(base, "lanes[0].c[1]", 0), "lanes[0].c[1]: c2 must be a finite number > 0, got 0");
    row("slopes, wrong count", edited(base, "lanes[0].c", array({1, 2, 3})),
        "lanes[0].c: the Pendubot has 2 subsystems");
    row("lambda zero", edited(base, "lanes[1].lambda[0]", 0), "lanes[1].lambda[0]: lambda1 must be a finite, non-zero");
    row("lambda, wrong count", edited(cart, "lanes[0].lambda", array({0.8})), "lanes[0].lambda: ");
    row("k negative", edited(base, "lanes[0].k", -1), "lanes[0].k: k must be a finite number ≥ 0, got -1");
    row("eta a string", edited(base, "lanes[0].eta", "fast"),
        "lanes[0].eta: must be a number, got the string \"fast\"");
    row("eta null", edited(base, "lanes[1].eta", QJsonValue::Null), "lanes[1].eta: must be a number, got null");
    row("dbar negative", edited(base, "lanes[1].dbar[0]", -0.1), "lanes[1].dbar[0]: dbar1 must be");
    row("mismatch unknown", edited(base, "lanes[0].mismatch", "soft"),
        "lanes[0].mismatch: must be \"sgn\", \"sat\", \"none\"");
    row("s_scale zero", edited(base, "lanes[1].s_scale", 0), "lanes[1].s_scale: s_scale must be a finite number > 0");
    row("singular threshold negative", edited(base, "lanes[0].singular_threshold", -1),
        "lanes[0].singular_threshold: the singularity threshold must be > 0");
    // The fuzzy block.
    row("fuzzy missing", edited(base, "lanes[1].fuzzy", kRemove), "lanes[1].fuzzy: missing");
    row("k1 zero", edited(base, "lanes[1].fuzzy.k1", 0), "lanes[1].fuzzy.k1: k1 must be a finite number > 0");
    row("peaks not increasing", edited(base, "lanes[1].fuzzy.peaks[3]", -0.5),
        "lanes[1].fuzzy.peaks: fuzzy peaks must increase: p4 = -0.5 is not above p3 = -0.333");
    row("peaks equal", edited(base, "lanes[1].fuzzy.peaks[6]", 0.667),
        "lanes[1].fuzzy.peaks: fuzzy peaks must increase: p7");
    row("peaks, six of seven", edited(base, "lanes[1].fuzzy.peaks[6]", kRemove),
        "lanes[1].fuzzy.peaks: needs 7 values (one per fuzzy set A..G), got 6");
    row("centre null", edited(base, "lanes[1].fuzzy.centres[0]", QJsonValue::Null),
        "lanes[1].fuzzy.centres[0]: must be a number");
    // Simulation: the allowed values are the core's words, on the field.
    row("simulation missing", edited(base, "simulation", kRemove), "simulation: missing");
    row("ts zero", edited(base, "simulation.ts", 0), "simulation.ts: the sample period Ts must be a finite number > 0");
    row("ts negative", edited(base, "simulation.ts", -0.001), "simulation.ts: the sample period Ts must be");
    row("ts above 1 s", edited(base, "simulation.ts", 2),
        "simulation.ts: the sample period Ts must be at most 1 s, got 2");
    row("ts above the duration", edited(edited(base, "duration", 0.5), "simulation.ts", 0.8),
        "duration: duration (0.5 s) is shorter than one sample period Ts (0.8 s)");
    row("substeps fractional", edited(base, "simulation.substeps", 2.5), "simulation.substeps: must be a whole number");
    row("substeps zero", edited(base, "simulation.substeps", 0), "simulation.substeps: substeps must be between 1 and");
    row("integrator unknown", edited(base, "simulation.integrator", "euler"),
        "simulation.integrator: must be \"rk4\" or");
    row("abs_tol zero", edited(base, "simulation.abs_tol", 0), "simulation.abs_tol: integrator tolerances must be");
    row("rel_tol missing", edited(base, "simulation.rel_tol", kRemove), "simulation.rel_tol: missing");
    row("divergence limit zero", edited(base, "simulation.divergence_limit", 0),
        "simulation.divergence_limit: the divergence limit must be > 0");
    row("disturbance on a string", edited(base, "simulation.disturbance.on", "yes"),
        "simulation.disturbance.on: must be true or false");
    row("amplitude negative", edited(base, "simulation.disturbance.amplitude", -0.1),
        "simulation.disturbance.amplitude: the disturbance amplitude must be ≥ 0");
    row("seed missing", edited(base, "simulation.disturbance.seed", kRemove), "simulation.disturbance.seed: missing");
    // Events.
    row("events missing", edited(base, "events", kRemove), "events: missing");
    row("event not a string", edited(base, "events", QJsonArray{5}), "events[0]: must be a string");
    row("event not an event", edited(base, "events", QJsonArray{"c1=5"}), "events[0]: an event starts with @");
    row("event for a lane the preset lacks", edited(base, "events", QJsonArray{"@10 edit lanes=4 c1=5"}),
        "events[0]: lanes=4 names a lane the preset does not have (it has 2)");
    row("events out of order", edited(base, "events", QJsonArray{"@10 edit lanes=1 c1=5", "@5 edit lanes=1 c1=6"}),
        "events[1]: @5 comes after @10");
    // Words for people.
    row("name a number", edited(base, "name", 5), "name: must be a string");
    row("description an object", edited(base, "description", QJsonObject{}), "description: must be a string");
    // Not valid JSON, though Qt's parser takes it (refused by key path).
    row("duplicate key", R"({"schema_version": 2, "duration": -1, "duration": 0.3})",
        "not valid JSON: duration: the key appears twice");
    row("duplicate nested key", QByteArray(base).replace("\"ts\": 0.001", "\"ts\": 0.001, \"ts\": 0.002"),
        "not valid JSON: simulation.ts: the key appears twice");
    row("duplicate key spelled with an escape", R"({"name": "a", "n\u0061me": "b"})",
        "not valid JSON: name: the key appears twice");
    row("raw NUL in a string", withNul("{\"name\": \"a\0b\"}"),
        "not valid JSON: 'name': a raw control character (U+0000)");
    row("raw tab in a string", "{\"description\": \"a\tb\"}",
        "not valid JSON: 'description': a raw control character (U+0009)");
    row("lone high surrogate", R"({"name": "\ud800"})",
        "not valid JSON: 'name': \\ud800 is half of a UTF-16 surrogate");
    row("lone low surrogate", R"({"lanes": [{"controller": "\udc00x"}]})",
        "not valid JSON: 'lanes[0].controller': \\udc00 is half");
    row("high surrogate then a non-surrogate", R"({"name": "\ud800\u0041"})", "\\ud800 is half");
    row("duplicate key with a NUL escape", R"({"a\u0000b": "x", "a\u0000b": 1})", "the key appears twice");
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

void TestPreset::anIdealPresetMayPlotTheMismatch()
{
    // The lab records u_applied, d_eff and D on every run (an ideal plant's are u, d and Σα d), so
    // a row of them chosen on an ideal run is saved and read back.
    io::PresetDocument doc{Scenario::paper("pendubot"), {}, {}, {{"x1"}, {"d_eff", "D"}, {"u", "u_applied"}}};
    const auto r = presetFromJson(presetToJson(doc));
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.plots, doc.plots);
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

// ---- limits, migration, lanes, events ---------------------------------------------------

void TestPreset::limitsAreTheCoresWords()
{
    // The reader restates no limit: its message carries the core's sentence for the same value.
    core::SimulationConfig c;
    c.ts = 2.0;
    const std::string core = core::validate(c).value();
    const auto r = presetFromJson(edited(presetToJson(Scenario::paper("pendubot")), "simulation.ts", 2));
    QVERIFY(!r.ok());
    QVERIFY2(r.error.startsWith("simulation.ts: ") && r.error.contains(QString::fromStdString(core)),
             qPrintable(r.error));
    core::ControllerParams p = core::paperParams(*core::makePlant("pendubot"));
    p.eta = -1.0;
    const std::string coreEta = core::validate(p).value();
    const auto e = presetFromJson(edited(presetToJson(Scenario::paper("pendubot")), "lanes[1].eta", -1));
    QVERIFY2(e.error.startsWith("lanes[1].eta: ") && e.error.contains(QString::fromStdString(coreEta)),
             qPrintable(e.error));
}

void TestPreset::extremeButValidValuesLoad()
{
    // A duration of 1e300 s is a valid scenario; what a run may cost is the run's budget
    // (RunBudget), so the preset is not refused with a command-line option's limit.
    const auto r = presetFromJson(edited(presetToJson(Scenario::paper("pendubot")), "duration", 1e300));
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.scenario->duration, 1e300);
    // Ts equal to the duration: two rows, allowed.
    const auto eq = presetFromJson(
        edited(edited(presetToJson(Scenario::paper("pendubot")), "duration", 0.5), "simulation.ts", 0.5));
    QVERIFY2(eq.ok(), qPrintable(eq.error));
}

void TestPreset::schemaOneMigrates_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("the paper's Pendubot as shipped by schema 1") << "pendubot-paper-k1-0.01.json";
    QTest::newRow("a cart whose two controllers differ") << "cart-tuned.json";
}

void TestPreset::schemaOneMigrates()
{
    QFETCH(QString, file);
    const QString path = QStringLiteral(HSMC_TEST_DATA "/v1/") + file;
    QVERIFY(readAll(path).contains("\"schema_version\": 1"));
    const auto r = loadPreset(path);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.schemaVersion, 1);
    QVERIFY2(r.note.contains("schema 1") && r.note.contains("schema 2"), qPrintable(r.note));
    QVERIFY(r.events.empty());
    const Scenario& s = *r.scenario;
    QCOMPARE(s.lanes.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(s.lanes[0].controller), QStringLiteral("hrsmc"));
    QCOMPARE(QString::fromStdString(s.lanes[1].controller), QStringLiteral("hrfsmc"));
    Scenario expected;
    if (file.startsWith("pendubot")) {
        expected = Scenario::paper("pendubot", 0.01);
    } else {
        // Typed from the committed file: "hrsmc" is lane 0, "hrfsmc" lane 1.
        expected = Scenario::paper("cart-double-pendulum", 5.0);
        expected.plantParams = {{"M", 2.5}};
        expected.x0 = {-0.05, 0, 0.1, 0, 0.2, 0};
        expected.duration = 4.0;
        auto& a = expected.lanes[0].params;
        a.c = {7, 4, 2};
        a.k = 3;
        a.eta = 9;
        a.mismatch = MismatchTerm::Sat;
        auto& b = expected.lanes[1].params;
        b.c = {6, 3.5, 1.5};
        b.k = 4;
        b.fuzzy.k1 = 2.5;
        b.mismatch = MismatchTerm::None;
        a.fuzzy.k1 = 5.0;
        expected.sim.seed = 7;
    }
    QCOMPARE(test::firstDifference(s, expected), QString());
    QCOMPARE(r.info.name, presetInfoFromFile(path).name);

    // Saved again it is schema 2, with the same run and words, and loads without a note.
    QTemporaryDir dir;
    const QString again = dir.filePath("again.json");
    QString error;
    QVERIFY2(savePreset(again, PresetDocument{s, r.info, r.events, r.plots}, &error), qPrintable(error));
    const QJsonObject o = QJsonDocument::fromJson(readAll(again)).object();
    QCOMPARE(o.value("schema_version").toInt(), 2);
    QVERIFY(!o.contains("hrsmc") && !o.contains("hrfsmc"));
    QCOMPARE(o.value("lanes").toArray().size(), 2);
    QCOMPARE(o.value("lanes").toArray().at(1).toObject().value("controller").toString(), QStringLiteral("hrfsmc"));
    const auto back = loadPreset(again);
    QVERIFY2(back.ok(), qPrintable(back.error));
    QVERIFY(back.note.isEmpty());
    QCOMPARE(back.schemaVersion, 2);
    QCOMPARE(test::firstDifference(*back.scenario, expected), QString());
    QCOMPARE(back.info.name, r.info.name);
}

void TestPreset::schemaOneRefusalsNameItsFields()
{
    const QByteArray v1 = readAll(QStringLiteral(HSMC_TEST_DATA "/v1/pendubot-paper-k1-0.01.json"));
    QVERIFY(!v1.isEmpty());
    auto refused = [](const QByteArray& json, const char* expected) {
        const auto r = presetFromJson(json);
        return !r.ok() && r.error.contains(QString::fromUtf8(expected)) ? QString() : r.error;
    };
    QCOMPARE(refused(edited(v1, "hrsmc.c[1]", 0), "hrsmc.c[1]: c2 must be a finite number > 0"), QString());
    QCOMPARE(refused(edited(v1, "hrfsmc.fuzzy.k1", -1), "hrfsmc.fuzzy.k1: k1 must be"), QString());
    QCOMPARE(refused(edited(v1, "hrfsmc", kRemove), "hrfsmc: missing"), QString());
    // Schema-2 fields are not schema 1's.
    QCOMPARE(refused(edited(v1, "lanes", QJsonArray{}), "unknown field 'lanes'"), QString());
    QCOMPARE(refused(edited(v1, "events", QJsonArray{}), "unknown field 'events'"), QString());
    QCOMPARE(refused(edited(v1, "hrsmc.controller", "hrsmc"), "unknown field 'hrsmc.controller'"), QString());
}

void TestPreset::lanesRoundTrip()
{
    for (const std::vector<std::string>& ids :
         {std::vector<std::string>{"hrfsmc"}, std::vector<std::string>{"hrsmc", "hrfsmc", "hrsmc"},
          std::vector<std::string>{"hrfsmc", "hrsmc", "hrfsmc", "hrsmc"}}) {
        Scenario s = Scenario::paper("cart-double-pendulum", 0.5);
        s.lanes.clear();
        for (std::size_t i = 0; i < ids.size(); ++i) {
            core::Lane lane{ids[i], core::paperParams(*core::makePlant(s.plant), 0.5)};
            lane.params.k = 1.0 + static_cast<double>(i);  // tell the lanes apart
            s.lanes.push_back(lane);
        }
        const QByteArray json = presetToJson(s);
        const auto r = presetFromJson(json);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.scenario->lanes.size(), ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) {
            QCOMPARE(r.scenario->lanes[i].controller, ids[i]);
            QCOMPARE(r.scenario->lanes[i].params.k, 1.0 + static_cast<double>(i));
        }
        QCOMPARE(presetToJson(*r.scenario), json);
    }
    // Five lanes are more than a scenario runs: the core's words, on "lanes".
    Scenario five = Scenario::paper("pendubot");
    five.lanes.resize(5, five.lanes.front());
    const auto r = presetFromJson(presetToJson(five));
    QVERIFY(!r.ok());
    QVERIFY2(r.error.startsWith("lanes: a scenario runs 1 to 4"), qPrintable(r.error));
}

void TestPreset::eventsRoundTrip()
{
    PresetDocument doc{Scenario::paper("pendubot"), {QStringLiteral("with events"), {}}, {}, {}};
    core::Event edit;
    edit.sample = 1500;
    edit.lanes = 3;
    edit.changes = {{"c1", "6"}, {"mismatch", "sat"}};
    core::Event sim;
    sim.sample = 1500;
    sim.lanes = 0;
    sim.changes = {{"amplitude", "0.05"}};
    core::Event kick;
    kick.sample = 2000;
    kick.kind = core::EventKind::Kick;
    kick.joint = 1;
    kick.size = -0.25;
    kick.duration = 0.01;
    doc.events.add(edit);
    doc.events.add(sim);
    doc.events.add(kick);
    const QByteArray json = presetToJson(doc);
    // The file holds the event log's own text lines, in order (typed from EventLog.h's form).
    const QJsonArray lines = QJsonDocument::fromJson(json).object().value("events").toArray();
    QCOMPARE(lines.size(), 3);
    QCOMPARE(lines.at(0).toString(), QStringLiteral("@1500 edit lanes=3 c1=6 mismatch=sat"));
    QCOMPARE(lines.at(1).toString(), QStringLiteral("@1500 edit lanes=0 amplitude=0.05"));
    QCOMPARE(lines.at(2).toString(), QStringLiteral("@2000 kick joint=1 size=-0.25 duration=0.01"));
    const auto r = presetFromJson(json);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QVERIFY(r.events == doc.events);
    QCOMPARE(presetToJson(PresetDocument{*r.scenario, r.info, r.events, r.plots}), json);
    // No events: an empty list is written, and reads back empty.
    QVERIFY(presetToJson(Scenario::paper("pendubot")).contains("\"events\": []"));
}

void TestPreset::defaultPresetOfAPlant()
{
    QCOMPARE(defaultPresetFor("pendubot"), QStringLiteral(":/presets/pendubot-paper-k1-0.01.json"));
    QCOMPARE(defaultPresetFor("cart-double-pendulum"),
             QStringLiteral(":/presets/cart-double-pendulum-paper-k1-0.01.json"));
    QCOMPARE(defaultPresetFor("acrobot"), QString());
    // Found by what the file declares: the file's plant is the one asked for.
    for (const char* id : {"pendubot", "cart-double-pendulum"}) {
        const auto r = loadPreset(defaultPresetFor(id));
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.scenario->plant, std::string(id));
    }
}

QTEST_APPLESS_MAIN(TestPreset)
#include "tst_preset.moc"
