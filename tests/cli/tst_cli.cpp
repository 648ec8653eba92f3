// SPDX-License-Identifier: MIT
// hsmc-cli end to end: the real executable through QProcess.
#include "CsvFile.h"
#include "Near.h"
#include "io/Csv.h"

#include "CliRun.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

using hsmc::test::readTable;

namespace {

using Result = hsmc::test::CliResult;

Result runCli(const QStringList& args)
{
    return hsmc::test::runCli(args);
}

}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void runWritesPaperCase_data();
    void runWritesPaperCase();
    void badInputWritesNothing_data();
    void badInputWritesNothing();
    void negativeCentreToStdout();
    void emptyCsvNameIsBadInput();
    void stoppedRunKeepsTraceAndExits3_data();
    void stoppedRunKeepsTraceAndExits3();
    void sameSeedSameCsv();
    void csvToStdout();
    void boundsReportsSpecValues();
    void presetStartsTheRun();
    void badPresetWritesNothing();
    void presetEventsApplyAtTheirSample();
    void userTextCitesOnlyTheLab_data();
    void userTextCitesOnlyTheLab();
    void truePlantRun();
};

void TestCli::runWritesPaperCase_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    QTest::addColumn<int>("states");
    QTest::addColumn<double>("duration");  // SPEC §5: 5 s and 6 s
    QTest::newRow("pendubot hrsmc") << "pendubot"
                                    << "hrsmc" << 4 << 5.0;
    QTest::newRow("pendubot hrfsmc") << "pendubot"
                                     << "hrfsmc" << 4 << 5.0;
    QTest::newRow("cart hrsmc") << "cart-double-pendulum"
                                << "hrsmc" << 6 << 6.0;
    QTest::newRow("cart hrfsmc") << "cart-double-pendulum"
                                 << "hrfsmc" << 6 << 6.0;
}

void TestCli::runWritesPaperCase()
{
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    QFETCH(int, states);
    QFETCH(double, duration);
    QTemporaryDir dir;
    const QString csv = dir.filePath("trace.csv");
    const Result r = runCli({"run", "--plant", plant, "--controller", controller, "--csv", csv});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("settling"), r.out.constData());
    const auto table = readTable(csv);
    const int n = states / 2;
    // The header begins t, x1..x2n, u, s1..sn, Sn (the foundation issue's order).
    QStringList expected{"t"};
    for (int j = 1; j <= states; ++j) expected << QString("x%1").arg(j);
    expected << "u";
    for (int i = 1; i <= n; ++i) expected << QString("s%1").arg(i);
    expected << "Sn";
    for (int c = 0; c < expected.size(); ++c) QCOMPARE(QString::fromStdString(table.header[c]), expected[c]);
    // One row per 1 ms sample from 0 to the paper's duration inclusive.
    QCOMPARE(static_cast<double>(table.rows.size()), std::round(duration / 1e-3) + 1);
    QCOMPARE(table.rows.front()[0], 0.0);
    HSMC_COMPARE_NEAR(table.rows.back()[0], duration, 1e-9);
    // The plant is balanced at the end: every position within 0.02 of upright/home.
    for (int j = 1; j <= states; j += 2) HSMC_COMPARE_NEAR(table.rows.back()[j], 0.0, 0.02, QString("x%1").arg(j));
}

void TestCli::badInputWritesNothing_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList base{"run", "--controller", "hrsmc"};
    QTest::newRow("unknown plant") << QStringList{"run", "--plant", "segway", "--controller", "hrsmc"}
                                   << "unknown plant";
    QTest::newRow("wrong x0 length") << base + QStringList{"--x0", "0.1,0.2"} << "4 states";
    QTest::newRow("x0 not a number") << base + QStringList{"--x0", "0.1,abc,0,0"} << "not a finite number";
    QTest::newRow("ts zero") << base + QStringList{"--ts", "0"} << "Ts";
    QTest::newRow("ts negative") << base + QStringList{"--ts", "-0.001"} << "Ts";
    QTest::newRow("ts nan") << base + QStringList{"--ts", "nan"} << "not a finite number";
    QTest::newRow("k1 inf") << base + QStringList{"--k1", "inf"} << "not a finite number";
    QTest::newRow("unknown flag") << base + QStringList{"--fast"} << "Unknown option";
    QTest::newRow("unknown gain") << base + QStringList{"--gains", "c9=1"} << "unknown controller parameter";
    QTest::newRow("negative c") << base + QStringList{"--gains", "c1=-1"} << "c1 must be";
    // A negative fuzzy output centre would make eta(S_n) negative (the fuzzy editor refuses it too).
    QTest::newRow("negative y1") << QStringList{"run", "--controller", "hrfsmc", "--gains", "y1=-1"} << "y1";
    QTest::newRow("bad mismatch") << base + QStringList{"--mismatch", "tanh"} << "sgn, sat or none";
    QTest::newRow("no controller") << QStringList{"run"} << "--controller is required";
    QTest::newRow("unknown command") << QStringList{"simulate"} << "unknown command";
    // The true plant's options: refused, never clamped.
    QTest::newRow("plant error without %") << base + QStringList{"--plant-error", "theta1=20"} << "NAME=±P%";
    QTest::newRow("plant error unknown") << base + QStringList{"--plant-error", "m1=+20%"} << "unknown parameter 'm1'";
    QTest::newRow("plant error -100%") << base + QStringList{"--plant-error", "theta1=-100%"} << "above −1";
    QTest::newRow("plant error twice") << base + QStringList{"--plant-error", "g=1%,g=2%"} << "given twice";
    QTest::newRow("indefinite true plant")
        << base + QStringList{"--plant-error", "theta3=+100%"} << "positive-definite";
    QTest::newRow("friction unknown") << base + QStringList{"--friction", "cart_viscous=1"} << "joint1_viscous";
    QTest::newRow("friction negative") << base + QStringList{"--friction", "joint1_coulomb=-1"} << "≥ 0";
    QTest::newRow("u-max zero") << base + QStringList{"--u-max", "0"} << "--u-max";
    QTest::newRow("lag negative") << base + QStringList{"--lag", "-0.01"} << "--lag";
    QTest::newRow("delay fraction") << base + QStringList{"--delay", "1.5"} << "whole number of samples";
    QTest::newRow("sensor delay too long") << base + QStringList{"--sensor-delay", "1001"} << "0 to 1000";
    QTest::newRow("noise count") << base + QStringList{"--noise", "0.1,0.1"} << "one sigma or 4";
    QTest::newRow("noise and quantise") << base + QStringList{"--noise", "0.01", "--quantise", "4096"}
                                        << "either noisy or quantised";
    QTest::newRow("quantise zero") << base + QStringList{"--quantise", "0"} << "≥ 1";
}

void TestCli::badInputWritesNothing()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString csv = dir.filePath("never.csv");
    const Result r = runCli(args + QStringList{"--csv", csv});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QCOMPARE(r.err.count('\n') <= 2, true);  // one clear line (plus the --help hint)
    QVERIFY(!QFile::exists(csv));
    QVERIFY(r.out.isEmpty());
}

void TestCli::negativeCentreToStdout()
{
    // The CSV to standard output: refused before a single row, exit 2, the field named.
    const Result r = runCli({"run", "--controller", "hrfsmc", "--gains", "y1=-1", "--csv", "-"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains("y1"), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

void TestCli::emptyCsvNameIsBadInput()
{
    // --csv '' is bad input like any other (exit 2, the option named), not a failed write (exit 1).
    // Found by the fuzz target cliopts (tests/fuzz/regressions/cliopts/empty-csv-name.args).
    const Result r = runCli({"run", "--controller", "hrsmc", "--duration", "0.01", "--csv", ""});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains("--csv: the file name is empty"), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

void TestCli::stoppedRunKeepsTraceAndExits3_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList base{"run", "--controller", "hrsmc"};
    // Upright with link 1 turning at 999 rad/s: the rate leaves the ±1000 box after one sample,
    // before the link has turned past 90°.
    QTest::newRow("diverged") << base + QStringList{"--x0", "0,999,0,0"} << "diverged at t = 0.001 s";
    // Next to the singular weight lambda1 ≈ 1.896 the Pendubot falls over (it used to end at
    // x1 = −41.6 rad with exit 0 and "settling time 3.000 s").
    QTest::newRow("fell, Pendubot") << base + QStringList{"--gains", "lambda1=1.92"} << "fell at t = ";
    QTest::newRow("fell, cart double pendulum")
        << QStringList{"run", "--plant", "cart-double-pendulum", "--controller", "hrsmc", "--gains", "lambda2=-0.317"}
        << "lower rod";
}

void TestCli::stoppedRunKeepsTraceAndExits3()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString csv = dir.filePath("stopped.csv");
    const Result r = runCli(args + QStringList{"--csv", csv});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    // The trace up to the stop is written, every value finite; nothing settled.
    const auto table = readTable(csv);
    QVERIFY(!table.rows.empty());
    for (const auto& row : table.rows)
        for (double v : row) QVERIFY(std::isfinite(v));
    QVERIFY2(r.out.contains("settling time of the whole plant (positions)   not settled"), r.out.constData());
    QVERIFY2(!r.out.contains("3.000 s"), r.out.constData());
    if (message != "diverged at t = 0.001 s") {
        // Every row written stood inside the envelope: absolute angles within ±π/2 (Pendubot
        // link 2 = x1 + x3; the cart's lower rod x3, upper rod x1 + x3), the cart within ±1 m.
        const bool cart =
            table.header.size() > 1 && std::find(table.header.begin(), table.header.end(), "x6") != table.header.end();
        for (const auto& row : table.rows) {
            const double x1 = row[1], x3 = row[3];
            HSMC_COMPARE_NEAR(x1, -(x3), std::numbers::pi / 2);
            QVERIFY(std::abs(cart ? x3 : x1) <= std::numbers::pi / 2);
            if (cart) QVERIFY(std::abs(row[5]) <= 1.0);
        }
    }
}

void TestCli::sameSeedSameCsv()
{
    QTemporaryDir dir;
    const QStringList base{"run", "--controller", "hrfsmc", "--duration", "1"};
    QCOMPARE(runCli(base + QStringList{"--seed", "7", "--csv", dir.filePath("a.csv")}).exitCode, 0);
    QCOMPARE(runCli(base + QStringList{"--seed", "7", "--csv", dir.filePath("b.csv")}).exitCode, 0);
    QCOMPARE(runCli(base + QStringList{"--seed", "8", "--csv", dir.filePath("c.csv")}).exitCode, 0);
    auto bytes = [&](const char* name) {
        QFile f(dir.filePath(name));
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    QVERIFY(!bytes("a.csv").isEmpty());
    QCOMPARE(bytes("a.csv"), bytes("b.csv"));
    QVERIFY(bytes("a.csv") != bytes("c.csv"));
}

void TestCli::csvToStdout()
{
    const Result r = runCli({"run", "--controller", "hrsmc", "--duration", "0.01", "--csv", "-"});
    QCOMPARE(r.exitCode, 0);
    std::istringstream in(r.out.toStdString());
    std::string error;
    const auto table = hsmc::core::readCsv(in, error);
    QVERIFY2(table.has_value(), error.c_str());
    QCOMPARE(table->rows.size(), std::size_t{11});
    QVERIFY(r.err.contains("settling"));  // the metrics move to stderr
}

void TestCli::boundsReportsSpecValues()
{
    // SPEC §4: Pendubot 66.97 and 68.68; cart double pendulum 294.30, 98.10, 11.445.
    Result r = runCli({"bounds", "--plant", "pendubot"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("66.969") && r.out.contains("68.685"), r.out.constData());
    QVERIFY(r.out.contains("all slopes are within"));
    r = runCli({"bounds", "--plant", "cart-double-pendulum"});
    QVERIFY2(r.out.contains("294.300") && r.out.contains("98.100") && r.out.contains("11.445"), r.out.constData());
    r = runCli({"bounds", "--plant", "pendubot", "--gains", "c1=70"});
    QVERIFY2(r.out.contains("OUTSIDE"), r.out.constData());
    // A true plant's bounds beside the model's: the Pendubot's c_i0 are g times a function of the
    // θ alone, so g −10 % gives 0.9 × 66.9695 = 60.273 and 0.9 × 68.684 = 61.816.
    r = runCli({"bounds", "--plant", "pendubot", "--plant-error", "g=-10%"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("true plant: c1_0 = 60.27") && r.out.contains("true plant: c2_0 = 61.81"),
             r.out.constData());
    QVERIFY(!runCli({"bounds"}).out.contains("true plant"));
}

void TestCli::presetStartsTheRun()
{
    // The built-in k1 = 5 preset (SPEC §3: the paper compares k1 = 0.01 and k1 = 5).
    QTemporaryDir dir;
    const Result r = runCli({"run", "--preset", ":/presets/pendubot-paper-k1-5.json", "--controller", "hrfsmc",
                             "--duration", "0.5", "--csv", dir.filePath("p.csv")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("k1 = 5,"), r.out.constData());
    // The eta column is k1·|sat(S_n / S_scale)| with the default fuzzy set (SPEC §3).
    const auto table = readTable(dir.filePath("p.csv"));
    int eta = -1, sn = -1;
    for (int c = 0; c < static_cast<int>(table.header.size()); ++c) {
        if (table.header[c] == "eta") eta = c;
        if (table.header[c] == "Sn") sn = c;
    }
    QVERIFY(eta >= 0 && sn >= 0);
    for (const auto& row : table.rows) HSMC_COMPARE_NEAR(row[eta], 5.0 * std::min(1.0, std::abs(row[sn])), 1e-9);
}

void TestCli::badPresetWritesNothing()
{
    QTemporaryDir dir;
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"schema_version": 1, "plant": "pendubot", "x0": [0.1,)");
    bad.close();
    const QString csv = dir.filePath("never.csv");
    Result r = runCli({"run", "--preset", bad.fileName(), "--controller", "hrsmc", "--csv", csv});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--preset"), r.err.constData());
    QVERIFY(!QFile::exists(csv));
    r = runCli({"run", "--preset", ":/presets/pendubot-paper-k1-5.json", "--plant", "pendubot", "--controller", "hrsmc",
                "--csv", csv});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(!QFile::exists(csv));
}

void TestCli::presetEventsApplyAtTheirSample()
{
    // A preset's event log replays: an edit at sample 500 (t = 0.5 s at Ts = 1 ms) cannot change
    // the past, so every row before it equals the run without the event, and the run after it
    // differs (the switching gain k dropped from 3.7 to 0.5).
    QTemporaryDir dir;
    QFile builtin(HSMC_PRESETS_DIR "/pendubot-paper-k1-5.json");  // the file built into hsmc-cli
    QVERIFY(builtin.open(QIODevice::ReadOnly));
    const QByteArray text = builtin.readAll();
    QVERIFY(text.contains("\"events\": []"));  // the built-in preset records no events
    QByteArray withEvents = text;
    withEvents.replace("\"events\": []", "\"events\": [\"@500 edit lanes=3 k=0.5\"]");
    QFile f(dir.filePath("events.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(withEvents);
    f.close();
    const QStringList common{"run", "--controller", "hrsmc", "--duration", "1", "--preset"};
    QCOMPARE(runCli(common + QStringList{f.fileName(), "--csv", dir.filePath("e.csv")}).exitCode, 0);
    QCOMPARE(
        runCli(common + QStringList{":/presets/pendubot-paper-k1-5.json", "--csv", dir.filePath("n.csv")}).exitCode, 0);
    const auto edited = readTable(dir.filePath("e.csv"));
    const auto plain = readTable(dir.filePath("n.csv"));
    QCOMPARE(edited.rows.size(), std::size_t{1001});
    QCOMPARE(plain.rows.size(), edited.rows.size());
    for (std::size_t k = 0; k < 500; ++k) QVERIFY2(edited.rows[k] == plain.rows[k], qPrintable(QString::number(k)));
    bool differs = false;
    for (std::size_t k = 500; k < edited.rows.size(); ++k) differs = differs || edited.rows[k] != plain.rows[k];
    QVERIFY(differs);
}

void TestCli::userTextCitesOnlyTheLab_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::newRow("overview") << QStringList{"--help"};
    QTest::newRow("run --help") << QStringList{"run", "--help"};
    QTest::newRow("bounds --help") << QStringList{"bounds", "--help"};
    QTest::newRow("compare --help") << QStringList{"compare", "--help"};
    QTest::newRow("bounds") << QStringList{"bounds", "--plant", "cart-double-pendulum"};
    QTest::newRow("presets") << QStringList{"presets"};
}

void TestCli::userTextCitesOnlyTheLab()
{
    // A user has the lab and its help pages, not the developers' files: nothing the CLI prints
    // points at a specification or a path outside the product.
    QFETCH(QStringList, args);
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, 0);
    const QByteArray text = r.out + r.err;
    QVERIFY(text.size() > 40);
    for (const char* outside : {"SPEC", "../shared", "seed-paper"})
        QVERIFY2(!text.contains(outside), qPrintable(QString("'%1' in: %2").arg(outside, QString::fromUtf8(text))));
}

void TestCli::truePlantRun()
{
    // The issue's example: the cart's lower rod 20 % heavier than the model, a force limit of 8 N
    // and an actuation delay of 2 samples. The trace gains u_applied and y1..y6 after d3; the
    // plant receives the controller's u of two samples before, limited to ±8 N.
    QTemporaryDir dir;
    const QString csv = dir.filePath("real.csv");
    const Result r = runCli({"run", "--plant", "cart-double-pendulum", "--controller", "hrsmc", "--plant-error",
                             "m1=+20%", "--u-max", "8", "--delay", "2", "--csv", csv});
    QVERIFY2(r.exitCode == 0 || r.exitCode == 3, r.err.constData());
    QVERIFY2(r.out.contains("true plant: m1 +20%, |u| ≤ 8, actuation delay 2 samples"), r.out.constData());
    const auto table = readTable(csv);
    const auto col = [&](const char* name) {
        return static_cast<std::size_t>(std::find(table.header.begin(), table.header.end(), name) -
                                        table.header.begin());
    };
    QCOMPARE(table.header.size(), col("d3") + 10);
    QCOMPARE(col("D"), col("d3") + 9);
    QCOMPARE(col("u_applied"), col("d3") + 1);
    QCOMPARE(col("y6"), col("d3") + 7);
    QVERIFY(table.rows.size() > 100);
    bool bound = false;
    for (std::size_t k = 0; k < table.rows.size(); ++k) {
        const double applied = table.rows[k][col("u_applied")];
        const double expected = k < 2 ? 0.0 : std::clamp(table.rows[k - 2][col("u")], -8.0, 8.0);
        QCOMPARE(applied, expected);
        bound = bound || std::abs(table.rows[k][col("u")]) > 8.0;
        for (int j = 1; j <= 6; ++j)  // no sensor effect: the controller saw the true state
            QCOMPARE(table.rows[k][col(("y" + std::to_string(j)).c_str())],
                     table.rows[k][col(("x" + std::to_string(j)).c_str())]);
    }
    QVERIFY2(bound, "the force limit never bound");
    // The realistic presets run from the command line, and both controllers still keep the plant up
    // (the runs finish: exit 0, no fall).
    for (const char* plant : {"pendubot", "cart-double-pendulum"})
        for (const char* controller : {"hrsmc", "hrfsmc"}) {
            const Result p =
                runCli({"run", "--preset", QStringLiteral(":/presets/%1-realistic-k1-0.01.json").arg(plant),
                        "--controller", controller, "--csv", dir.filePath("p.csv")});
            QVERIFY2(p.exitCode == 0, p.err.constData());
            QVERIFY2(p.out.contains("true plant: "), p.out.constData());
            QVERIFY(readTable(dir.filePath("p.csv")).header.back() == "D");
        }
    // The ideal plant's trace keeps today's columns.
    QCOMPARE(runCli({"run", "--controller", "hrsmc", "--duration", "0.01", "--csv", dir.filePath("i.csv")}).exitCode,
             0);
    QCOMPARE(readTable(dir.filePath("i.csv")).header.back(), std::string("d2"));
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
