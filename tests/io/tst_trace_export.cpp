// SPDX-License-Identifier: MIT
// Trace CSV export (ui/io/TraceExport.h): what is written reads back through core::readCsv bit
// for bit, the preset in the comments replays the scenario, and a failed export changes nothing.
#include "ScenarioCompare.h"
#include "TestFiles.h"
#include "TraceExport.h"
#include "io/Csv.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <fstream>
#include <random>
#include <vector>

using namespace hsmc;
using namespace hsmc::io;
using core::Sample;
using core::Scenario;

Q_DECLARE_METATYPE(core::Scenario)
Q_DECLARE_METATYPE(std::vector<core::Sample>)

namespace {

using hsmc::test::readAll;
using hsmc::test::writeAll;

// A real side-by-side run of s for `steps` samples.
std::pair<std::vector<Sample>, std::vector<Sample>> run(const Scenario& s, int steps)
{
    auto sim = core::makeSimulator(s);
    std::vector<Sample> a, b;
    std::vector<Sample> row(2);
    for (int k = 0; k < steps && sim.step(row); ++k) {
        a.push_back(row[0]);
        b.push_back(row[1]);
    }
    return {a, b};
}

// Samples whose every field is a random double (any exponent, both signs, subnormals): the
// hardest case for text round trips. NaN is left out: its payload is not a number to compare.
std::vector<Sample> randomSamples(int count, int n, std::uint64_t seed)
{
    std::mt19937_64 gen(seed);
    auto any = [&] {
        while (true) {
            const double v = std::bit_cast<double>(gen());
            if (std::isfinite(v)) return v;
        }
    };
    std::vector<Sample> out(count);
    for (auto& s : out) {
        s.t = any();
        for (int j = 0; j < 2 * n; ++j) s.x[j] = any();
        s.control.u = any();
        for (int i = 0; i < n; ++i) {
            s.control.surfaces.s[i] = any();
            s.d[i] = any();
        }
        for (int i = 0; i + 1 < n; ++i) s.control.surfaces.layers[i] = any();
        s.control.surfaces.Sn = any();
        s.control.eta = any();
        s.control.uEquivalent = any();
        s.control.uReaching = any();
        s.control.uSwitching = any();
        s.control.uMismatch = any();
        s.uApplied = any();
        for (int j = 0; j < 2 * n; ++j) s.seen[j] = any();
        s.effectiveMismatch = any();
        s.control.lumpedBound = any();
    }
    return out;
}

// The values of one CSV row, in core::CsvWriter's column order (without `controller`).
std::vector<double> expectedRow(const Sample& s, int n, bool truePlant)
{
    std::vector<double> v{s.t};
    for (int j = 0; j < 2 * n; ++j) v.push_back(s.x[j]);
    v.push_back(s.control.u);
    for (int i = 0; i < n; ++i) v.push_back(s.control.surfaces.s[i]);
    v.push_back(s.control.surfaces.Sn);
    for (int i = 0; i + 1 < n; ++i) v.push_back(s.control.surfaces.layers[i]);
    for (double x :
         {s.control.eta, s.control.uEquivalent, s.control.uReaching, s.control.uSwitching, s.control.uMismatch})
        v.push_back(x);
    for (int i = 0; i < n; ++i) v.push_back(s.d[i]);
    if (truePlant) {
        v.push_back(s.uApplied);
        for (int j = 0; j < 2 * n; ++j) v.push_back(s.seen[j]);
        v.push_back(s.effectiveMismatch);
        v.push_back(s.control.lumpedBound);
    }
    return v;
}

}  // namespace

class TestTraceExport : public QObject {
    Q_OBJECT

private slots:
    void readsBackBitForBit_data();
    void readsBackBitForBit();
    void streamingWriterMatchesExport();
    void unequalLanes();
    void commentsAreOneJsonLineEach();
    void csvWithoutPresetIsRefused_data();
    void csvWithoutPresetIsRefused();
    void failedExportLeavesOldFile_data();
    void failedExportLeavesOldFile();
    void cancelledWriterLeavesOldFile();
};

void TestTraceExport::readsBackBitForBit_data()
{
    QTest::addColumn<Scenario>("scenario");
    QTest::addColumn<std::vector<Sample>>("hrsmc");
    QTest::addColumn<std::vector<Sample>>("hrfsmc");

    const Scenario pendubot = Scenario::paper("pendubot", 5.0);
    auto [pa, pb] = run(pendubot, 300);
    QTest::newRow("pendubot, a real run") << pendubot << pa << pb;

    Scenario cart = Scenario::paper("cart-double-pendulum", 0.01);
    cart.sim.seed = 18446744073709551557ULL;  // a 64-bit seed must replay too
    auto [ca, cb] = run(cart, 300);
    QTest::newRow("cart double pendulum, a real run, 64-bit seed") << cart << ca << cb;

    QTest::newRow("pendubot, random doubles") << pendubot << randomSamples(200, 2, 7) << randomSamples(200, 2, 8);
    QTest::newRow("cart, random doubles") << cart << randomSamples(200, 3, 9) << randomSamples(200, 3, 10);
    // About 3 MB of text: the writer hands it to the file in several blocks.
    QTest::newRow("cart, random doubles, several write blocks")
        << cart << randomSamples(4000, 3, 11) << randomSamples(4000, 3, 12);
    QTest::newRow("no samples") << pendubot << std::vector<Sample>{} << std::vector<Sample>{};

    // A plant that is not its model: its preset carries true_plant, its rows u_applied, y1..y2n.
    Scenario real = Scenario::paper("cart-double-pendulum", 0.01);
    real.truePlant.error["m1"] = 0.2;
    real.truePlant.actuationDelay = 1;
    real.truePlant.measurement = core::Measurement::Noise;
    real.truePlant.noiseSigma = {1e-3, 1e-2, 1e-3, 1e-2, 1e-4, 1e-3};
    auto [ra, rb] = run(real, 300);
    QTest::newRow("cart double pendulum, true plant, a real run") << real << ra << rb;
    QTest::newRow("cart, true plant, random doubles") << real << randomSamples(200, 3, 13) << randomSamples(200, 3, 14);
}

void TestTraceExport::readsBackBitForBit()
{
    QFETCH(Scenario, scenario);
    QFETCH(std::vector<Sample>, hrsmc);
    QFETCH(std::vector<Sample>, hrfsmc);
    const int n = core::makePlant(scenario.plant)->subsystems();
    const bool truePlant = !scenario.truePlant.ideal();

    QTemporaryDir dir;
    const QString path = dir.filePath("run.csv");
    QString error;
    QVERIFY2(exportTraceCsv(path, scenario, hrsmc, hrfsmc, &error), qPrintable(error));

    std::ifstream in(path.toStdString());
    std::string why;
    const auto table = core::readCsv(in, why, {"controller"});
    QVERIFY2(table, why.c_str());

    std::vector<std::string> header{"controller"};
    for (const auto& c : core::CsvWriter::columns(n, truePlant)) header.push_back(c);
    QCOMPARE(table->header, header);
    QCOMPARE(table->rows.size(), hrsmc.size() + hrfsmc.size());

    for (std::size_t r = 0; r < table->rows.size(); ++r) {
        // Rows alternate HRSMC, HRFSMC for each control sample.
        const bool first = r % 2 == 0;
        const Sample& s = (first ? hrsmc : hrfsmc)[r / 2];
        QCOMPARE(QString::fromStdString(table->text[r].at(0)), QString(first ? "HRSMC" : "HRFSMC"));
        const auto expected = expectedRow(s, n, truePlant);
        QCOMPARE(table->rows[r].size(), expected.size());
        for (std::size_t c = 0; c < expected.size(); ++c)
            QVERIFY2(test::sameBits(table->rows[r][c], expected[c]),
                     qPrintable(QStringLiteral("row %1, column %2: %3 vs %4")
                                    .arg(r)
                                    .arg(QString::fromStdString(header[c + 1]))
                                    .arg(table->rows[r][c], 0, 'g', 17)
                                    .arg(expected[c], 0, 'g', 17)));
    }

    const auto replay = presetFromCsvComments(path);
    QVERIFY2(replay.ok(), qPrintable(replay.error));
    QCOMPARE(test::firstDifference(*replay.scenario, scenario), QString());

    // The in-memory text is the file's bytes.
    QCOMPARE(traceCsv(scenario, hrsmc, hrfsmc), readAll(path));
}

void TestTraceExport::streamingWriterMatchesExport()
{
    const Scenario s = Scenario::paper("pendubot");
    const auto [a, b] = run(s, 200);
    QTemporaryDir dir;
    TraceCsvWriter writer;
    QString error;
    QVERIFY2(writer.open(dir.filePath("live.csv"), s, &error), qPrintable(error));
    QVERIFY(writer.isOpen());
    // Nothing is visible at the target until commit.
    QVERIFY(!QFile::exists(dir.filePath("live.csv")));
    for (std::size_t k = 0; k < a.size(); ++k) {
        writer.append(Lane::Hrsmc, a[k]);
        writer.append(Lane::Hrfsmc, b[k]);
    }
    QVERIFY2(writer.commit(&error), qPrintable(error));
    QVERIFY(!writer.isOpen());
    QCOMPARE(readAll(dir.filePath("live.csv")), traceCsv(s, a, b));
}

void TestTraceExport::unequalLanes()
{
    // One lane stopped early (e.g. a divergence): the longer one's remaining rows follow.
    const Scenario s = Scenario::paper("pendubot");
    const auto a = randomSamples(5, 2, 1);
    const auto b = randomSamples(3, 2, 2);
    std::istringstream in(traceCsv(s, a, b).toStdString());
    std::string why;
    const auto table = core::readCsv(in, why, {"controller"});
    QVERIFY2(table, why.c_str());
    QStringList order;
    for (const auto& t : table->text) order << QString::fromStdString(t[0]);
    QCOMPARE(order, QStringList({"HRSMC", "HRFSMC", "HRSMC", "HRFSMC", "HRSMC", "HRFSMC", "HRSMC", "HRSMC"}));
    QVERIFY(test::sameBits(table->rows[7][0], a[4].t));
}

void TestTraceExport::commentsAreOneJsonLineEach()
{
    // A description with a newline and a '#' must not break the comment block or the table:
    // the JSON escapes the newline, so each JSON line is one "# " line.
    const Scenario s = Scenario::paper("cart-double-pendulum", 5.0);
    const PresetInfo info{"trace # 1", "first line\nsecond line, with, commas"};
    const QByteArray csv = traceCsv(s, randomSamples(2, 3, 3), randomSamples(2, 3, 4), nullptr, info);
    const QList<QByteArray> lines = csv.split('\n');
    int comments = 0;
    while (lines[comments].startsWith('#')) ++comments;
    QVERIFY(comments > 10);
    QVERIFY(lines[comments].startsWith("controller,t,x1,"));
    QCOMPARE(lines.size() - comments, 1 + 4 + 1);  // header, 4 rows, the empty piece after the last '\n'
    const auto r = presetFromCsvText(csv);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(test::firstDifference(*r.scenario, s), QString());
    // The comment block holds exactly presetToJson's lines, each behind "# ".
    QByteArray json;
    for (int i = 0; i < comments; ++i)
        if (lines[i].startsWith("# ") && !lines[i].startsWith("# ---")) json += lines[i].mid(2) + '\n';
    QVERIFY(json.contains(presetToJson(s, info)));
}

void TestTraceExport::csvWithoutPresetIsRefused_data()
{
    QTest::addColumn<QByteArray>("csv");
    QTest::addColumn<QString>("expected");
    QTest::newRow("a plain CSV") << QByteArray("t,x1\n0,1\n") << "no preset in its comments";
    QTest::newRow("preset cut off") << QByteArray("# --- preset ---\n# {\nt,x1\n0,1\n") << "cut off";
    QTest::newRow("preset broken") << QByteArray(
                                          "# --- preset ---\n# {\"schema_version\": 1}\n# --- end preset ---\nt\n0\n")
                                   << "the preset in the CSV comments: plant: missing";
}

void TestTraceExport::csvWithoutPresetIsRefused()
{
    QFETCH(QByteArray, csv);
    QFETCH(QString, expected);
    const auto r = presetFromCsvText(csv);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.contains(expected), qPrintable(r.error));

    QTemporaryDir dir;
    QVERIFY(writeAll(dir.filePath("x.csv"), csv));
    QCOMPARE(presetFromCsvComments(dir.filePath("x.csv")).error, r.error);
    QVERIFY(presetFromCsvComments(dir.filePath("missing.csv")).error.contains("missing.csv"));
}

void TestTraceExport::failedExportLeavesOldFile_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("parent is a file") << "parent-is-file";
    QTest::newRow("no room for the temporary file's name") << "long-name";
    QTest::newRow("invalid scenario") << "invalid";
}

void TestTraceExport::failedExportLeavesOldFile()
{
    QFETCH(QString, kind);
    QTemporaryDir dir;
    const QByteArray old = "t,x1\n0,1\n";
    Scenario s = Scenario::paper("pendubot");
    QString untouched = dir.filePath("run.csv");
    QString target = untouched;
    if (kind == "parent-is-file") target = untouched + "/run.csv";
    if (kind == "long-name") untouched = target = dir.filePath(QString(248, 'r') + ".csv");
    if (kind == "invalid") s.sim.ts = 0.0;
    QVERIFY(writeAll(untouched, old));

    const auto samples = randomSamples(10, 2, 5);
    QString error;
    QVERIFY(!exportTraceCsv(target, s, samples, samples, &error));
    QVERIFY2(!error.isEmpty(), "no reason given");
    QCOMPARE(readAll(untouched), old);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::NoDotAndDotDot).size(), 1);
}

void TestTraceExport::cancelledWriterLeavesOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("run.csv");
    QVERIFY(writeAll(path, "old"));
    const Scenario s = Scenario::paper("pendubot");
    const auto samples = randomSamples(10, 2, 6);
    {
        TraceCsvWriter writer;
        QVERIFY(writer.open(path, s));
        for (const auto& x : samples) writer.append(Lane::Hrsmc, x);
        writer.cancel();
        QVERIFY(!writer.commit());  // nothing to commit after a cancel
    }
    {
        TraceCsvWriter writer;  // destroyed without commit: discarded
        QVERIFY(writer.open(path, s));
        for (const auto& x : samples) writer.append(Lane::Hrfsmc, x);
    }
    QCOMPARE(readAll(path), QByteArray("old"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::NoDotAndDotDot).size(), 1);
}

QTEST_APPLESS_MAIN(TestTraceExport)
#include "tst_trace_export.moc"
