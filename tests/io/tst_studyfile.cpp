// SPDX-License-Identifier: MIT
// ui/io/StudyFile: study files read strictly (every refusal names the field), the base given as
// a built-in preset, a relative path or an embedded preset, the canonical text reading back to
// the same study, and the built-in studies all loading.
#include "io/Preset.h"
#include "io/StudyFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using hsmc::io::studyFromJson;

namespace {

// A valid grid study; `top` replaces or adds top-level members (raw JSON text after the key).
QByteArray gridStudy(const QByteArray& extra = {}, const QByteArray& grid = {})
{
    const QByteArray g = grid.isEmpty() ? QByteArray(R"({"axes": [{"name": "c1", "from": 4.5, "to": 7, "points": 4},
                                                               {"name": "k", "from": 1, "to": 8, "points": 3}]})")
                                        : grid;
    return R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "pendubot-paper-k1-0.01.json", )" +
           (extra.isEmpty() ? QByteArray() : extra + ", ") + R"("grid": )" + g + "}";
}

QByteArray mcStudy(const QByteArray& mc)
{
    return R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "pendubot-paper-k1-0.01.json", "monte_carlo": )" +
           mc + "}";
}

}  // namespace

class TestStudyFile : public QObject {
    Q_OBJECT
private slots:
    void readsAGrid();
    void refusals_data();
    void refusals();
    void canonicalTextReadsBack_data();
    void canonicalTextReadsBack();
    void baseRelativeToTheFile();
    void builtInStudiesLoad();
    void saveRefusesAnInvalidStudy();
};

void TestStudyFile::readsAGrid()
{
    const auto r = studyFromJson(gridStudy(R"("duration": 2, "seed": 7, "seed_per_cell": false)"));
    QVERIFY2(r.study, qPrintable(r.error));
    const auto& s = r.study->spec;
    QCOMPARE(s.form, hsmc::core::StudyForm::Grid);
    QCOMPARE(s.axes.size(), std::size_t{2});
    QCOMPARE(s.axes[0].name, std::string("c1"));
    QCOMPARE(s.axes[0].lo, 4.5);
    QCOMPARE(s.axes[0].hi, 7.0);
    QCOMPARE(s.axes[1].points, 3);
    QCOMPARE(hsmc::core::cellCount(s), std::size_t{12});  // 4 × 3
    QCOMPARE(s.base.duration, 2.0);
    QCOMPARE(s.base.plant, std::string("pendubot"));
    QCOMPARE(s.seed, std::uint64_t{7});
    QCOMPARE(s.perCellSeed, false);
    QCOMPARE(s.success.settleWithin, 5.0);                         // StudySpec's default
    QCOMPARE(r.study->colourBy, QStringLiteral("settling_time"));  // StudyDocument's default
    QCOMPARE(s.base.lanes.at(0).params.c[0], 5.807);               // the paper's c1 (the preset's)
}

void TestStudyFile::refusals_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("named");  // what the error must name

    QTest::newRow("not JSON") << QByteArray("{\"schema\": ") << "not JSON";
    QTest::newRow("duplicate key") << QByteArray(R"({"schema": "a", "schema": "hsmc-lab-study"})") << "schema";
    QTest::newRow("top level array") << QByteArray("[1]") << "not a study";
    QTest::newRow("unknown top-level field") << gridStudy(R"("colour": "red")") << "unknown field 'colour'";
    QTest::newRow("schema missing") << QByteArray(R"({"schema_version": 1})") << "schema: missing";
    QTest::newRow("schema wrong") << QByteArray(R"({"schema": "hsmc-lab-preset", "schema_version": 1})")
                                  << "schema: must be \"hsmc-lab-study\"";
    QTest::newRow("schema_version 2") << QByteArray(R"({"schema": "hsmc-lab-study", "schema_version": 2})")
                                      << "schema_version";
    QTest::newRow("base missing") << QByteArray(R"({"schema": "hsmc-lab-study", "schema_version": 1, "grid": {}})")
                                  << "base: missing";
    QTest::newRow("base a number") << QByteArray(
                                          R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": 3, "grid": {}})")
                                   << "base: must be";
    QTest::newRow("base not built in")
        << QByteArray(R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "nope.json", "grid": {}})")
        << "base: 'nope.json' is not a built-in preset";
    QTest::newRow("base absolute")
        << QByteArray(R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "/etc/passwd", "grid": {}})")
        << "base: '/etc/passwd' is an absolute path";
    QTest::newRow("base object invalid")
        << QByteArray(R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": {"schema_version": 2, "plant": 1},
                          "grid": {}})")
        << "base: ";
    QTest::newRow("duration negative") << gridStudy(R"("duration": -1)") << "duration: must be positive";
    QTest::newRow("duration text") << gridStudy(R"("duration": "5")") << "duration: must be a number";
    QTest::newRow("neither grid nor monte_carlo")
        << QByteArray(R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "pendubot-paper-k1-0.01.json"})")
        << "grid: missing";
    QTest::newRow("both") << gridStudy(R"("monte_carlo": {"runs": 3})") << "grid, monte_carlo";
    QTest::newRow("grid unknown field") << gridStudy({}, R"({"axes": [], "size": 3})") << "unknown field 'grid.size'";
    QTest::newRow("no axes") << gridStudy({}, R"({"axes": []})") << "grid.axes: must have one or two axes";
    QTest::newRow("three axes") << gridStudy({}, R"({"axes": [{}, {}, {}]})") << "grid.axes: must have one or two";
    QTest::newRow("axis not an object") << gridStudy({}, R"({"axes": [3]})") << "grid.axes[0]: must be an object";
    QTest::newRow("axis unknown field")
        << gridStudy({}, R"({"axes": [{"name": "c1", "from": 1, "to": 2, "points": 3, "step": 1}]})")
        << "unknown field 'grid.axes[0].step'";
    QTest::newRow("axis without name") << gridStudy({}, R"({"axes": [{"from": 1, "to": 2, "points": 3}]})")
                                       << "grid.axes[0].name: missing";
    QTest::newRow("axis from text") << gridStudy({}, R"({"axes": [{"name": "c1", "from": 1, "to": 2, "points": 3},
                                     {"name": "k", "from": "one", "to": 2, "points": 3}]})")
                                    << "grid.axes[1].from: must be a number";
    QTest::newRow("axis one point") << gridStudy({}, R"({"axes": [{"name": "c1", "from": 1, "to": 2, "points": 1}]})")
                                    << "grid.axes[0].points: must be at least 2";
    QTest::newRow("axis points fractional")
        << gridStudy({}, R"({"axes": [{"name": "c1", "from": 1, "to": 2, "points": 2.5}]})") << "grid.axes[0].points";
    QTest::newRow("axis spacing")
        << gridStudy({}, R"({"axes": [{"name": "c1", "from": 1, "to": 2, "points": 3, "spacing": "cubic"}]})")
        << "grid.axes[0].spacing: must be \"linear\" or \"log\"";
    QTest::newRow("axis unknown variable")
        << gridStudy({}, R"({"axes": [{"name": "c9", "from": 1, "to": 2, "points": 3}]})")
        << "grid.axes[0]: 'c9' is not a study variable";
    QTest::newRow("axis twice") << gridStudy({}, R"({"axes": [{"name": "k", "from": 1, "to": 2, "points": 3},
                                     {"name": "k", "from": 1, "to": 2, "points": 3}]})")
                                << "grid.axes[1]: k is varied twice";
    QTest::newRow("axis reversed") << gridStudy({}, R"({"axes": [{"name": "k", "from": 2, "to": 1, "points": 3}]})")
                                   << "grid.axes[0] (k): from (2) must be below to (1)";
    QTest::newRow("log axis through zero")
        << gridStudy({}, R"({"axes": [{"name": "amplitude", "from": 0, "to": 1, "points": 3, "spacing": "log"}]})")
        << "grid.axes[0] (amplitude): a log axis needs from > 0";
    QTest::newRow("runs zero") << mcStudy(R"({"runs": 0})") << "monte_carlo.runs: must be at least 1";
    QTest::newRow("runs missing") << mcStudy(R"({"vary": []})") << "monte_carlo.runs: missing";
    QTest::newRow("mc unknown field") << mcStudy(R"({"runs": 3, "draws": 2})") << "unknown field 'monte_carlo.draws'";
    QTest::newRow("distribution unknown")
        << mcStudy(R"({"runs": 3, "vary": [{"name": "k", "distribution": "beta", "low": 0, "high": 1}]})")
        << "monte_carlo.vary[0].distribution: must be \"uniform\" or \"normal\"";
    QTest::newRow("uniform with sd")
        << mcStudy(R"({"runs": 3, "vary": [{"name": "k", "distribution": "uniform", "low": 0, "high": 1, "sd": 1}]})")
        << "unknown field 'monte_carlo.vary[0].sd'";
    QTest::newRow("normal without sd")
        << mcStudy(R"({"runs": 3, "vary": [{"name": "k", "distribution": "normal", "mean": 3}]})")
        << "monte_carlo.vary[0].sd: missing";
    QTest::newRow("normal negative sd")
        << mcStudy(R"({"runs": 3, "vary": [{"name": "amplitude", "distribution": "normal", "mean": 0.1, "sd": 1},
                                           {"name": "k", "distribution": "normal", "mean": 3, "sd": -1}]})")
        << "monte_carlo.vary[1] (k): a standard deviation must be ≥ 0";
    QTest::newRow("uniform reversed")
        << mcStudy(R"({"runs": 3, "vary": [{"name": "k", "distribution": "uniform", "low": 2, "high": 1}]})")
        << "monte_carlo.vary[0] (k): a uniform range needs from ≤ to";
    QTest::newRow("seed negative") << gridStudy(R"("seed": -1)") << "seed: must be a whole number";
    QTest::newRow("seed fractional") << gridStudy(R"("seed": 1.5)") << "seed: must be a whole number";
    QTest::newRow("seed_per_cell text") << gridStudy(R"("seed_per_cell": "yes")") << "seed_per_cell";
    QTest::newRow("settle_within zero") << gridStudy(R"("success": {"settle_within": 0})")
                                        << "success.settle_within: must be positive";
    QTest::newRow("success unknown field")
        << gridStudy(R"("success": {"settle": 1})") << "unknown field 'success.settle'";
    QTest::newRow("colour_by unknown") << gridStudy(R"("colour_by": "speed")") << "colour_by: must be one of";
    QTest::newRow("name a number") << gridStudy(R"("name": 3)") << "name: must be";
}

void TestStudyFile::refusals()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, named);
    const auto r = studyFromJson(json);
    QVERIFY2(!r.study, json.constData());
    QVERIFY2(r.error.contains(named), qPrintable(QStringLiteral("'%1' does not name '%2'").arg(r.error, named)));
}

void TestStudyFile::canonicalTextReadsBack_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::newRow("grid, log axis") << gridStudy(
        R"("name": "n", "description": "d", "seed": 9, "colour_by": "iae")",
        R"({"axes": [{"name": "amplitude", "from": 0.01, "to": 1, "points": 5, "spacing": "log"}]})");
    QTest::newRow("monte carlo") << mcStudy(
        R"({"runs": 7, "vary": [{"name": "err.theta1", "distribution": "uniform", "low": -0.1, "high": 0.1},
                                           {"name": "x0.1", "distribution": "normal", "mean": 0.1, "sd": 0.02}]})");
}

void TestStudyFile::canonicalTextReadsBack()
{
    QFETCH(QByteArray, json);
    const auto first = studyFromJson(json);
    QVERIFY2(first.study, qPrintable(first.error));
    const QByteArray text = hsmc::io::studyToJson(*first.study);
    const auto again = studyFromJson(text);  // the base is embedded: no folder needed
    QVERIFY2(again.study, qPrintable(again.error + "\n" + text));
    QCOMPARE(hsmc::io::studyToJson(*again.study), text);
    const auto& a = first.study->spec;
    const auto& b = again.study->spec;
    QCOMPARE(b.form, a.form);
    QCOMPARE(b.axes.size(), a.axes.size());
    for (std::size_t i = 0; i < a.axes.size(); ++i) {
        QCOMPARE(b.axes[i].name, a.axes[i].name);
        QCOMPARE(b.axes[i].lo, a.axes[i].lo);
        QCOMPARE(b.axes[i].hi, a.axes[i].hi);
        QCOMPARE(b.axes[i].spacing, a.axes[i].spacing);
    }
    QCOMPARE(b.random.size(), a.random.size());
    for (std::size_t i = 0; i < a.random.size(); ++i) {
        QCOMPARE(b.random[i].kind, a.random[i].kind);
        QCOMPARE(b.random[i].a, a.random[i].a);
        QCOMPARE(b.random[i].b, a.random[i].b);
    }
    QCOMPARE(b.runs, a.runs);
    QCOMPARE(b.seed, a.seed);
    QCOMPARE(b.name, a.name);
    QCOMPARE(again.study->colourBy, first.study->colourBy);
    QCOMPARE(hsmc::io::presetToJson(b.base), hsmc::io::presetToJson(a.base));
}

void TestStudyFile::baseRelativeToTheFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkpath("presets"));
    auto base = hsmc::core::Scenario::paper("cart-double-pendulum");
    base.duration = 1.25;
    QString error;
    QVERIFY2(hsmc::io::savePreset(dir.filePath("presets/mine.json"), base, &error), qPrintable(error));
    QFile f(dir.filePath("study.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "presets/mine.json",
               "grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]}})");
    f.close();
    const auto r = hsmc::io::loadStudy(f.fileName());
    QVERIFY2(r.study, qPrintable(r.error));
    QCOMPARE(r.study->spec.base.plant, std::string("cart-double-pendulum"));
    QCOMPARE(r.study->spec.base.duration, 1.25);
    // Without the file's folder the same text has nothing to resolve the path against.
    const auto alone = studyFromJson(R"({"schema": "hsmc-lab-study", "schema_version": 1, "base": "presets/mine.json",
               "grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]}})");
    QVERIFY(!alone.study);
    QVERIFY2(alone.error.contains("base"), qPrintable(alone.error));
    // A missing file is named.
    QVERIFY(QFile::remove(dir.filePath("presets/mine.json")));
    const auto missing = hsmc::io::loadStudy(f.fileName());
    QVERIFY(!missing.study);
    QVERIFY2(missing.error.contains("base ('presets/mine.json')"), qPrintable(missing.error));
}

void TestStudyFile::builtInStudiesLoad()
{
    const QStringList studies = hsmc::io::builtInStudies();
    QCOMPARE(studies.size(), 4);
    for (const QString& path : studies) {
        const auto r = hsmc::io::loadStudy(path);
        QVERIFY2(r.study, qPrintable(path + ": " + r.error));
    }
    const auto mc = hsmc::io::loadStudy(":/studies/pendubot-model-errors-mc.json");
    QVERIFY(mc.study);
    QCOMPARE(mc.study->spec.form, hsmc::core::StudyForm::MonteCarlo);
    QCOMPARE(mc.study->spec.runs, std::size_t{200});
    const auto map = hsmc::io::loadStudy(":/studies/pendubot-map-16x16.json");
    QVERIFY(map.study);
    QCOMPARE(hsmc::core::cellCount(map.study->spec), std::size_t{256});
}

void TestStudyFile::saveRefusesAnInvalidStudy()
{
    QTemporaryDir dir;
    auto r = studyFromJson(gridStudy());
    QVERIFY(r.study);
    r.study->spec.axes[0].points = 1;
    QString error;
    const QString path = dir.filePath("bad.json");
    QVERIFY(!hsmc::io::saveStudy(path, *r.study, &error));
    QVERIFY2(error.contains("NOT saved"), qPrintable(error));
    QVERIFY(!QFile::exists(path));
}

QTEST_APPLESS_MAIN(TestStudyFile)
#include "tst_studyfile.moc"
