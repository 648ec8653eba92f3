// SPDX-License-Identifier: MIT
// hsmc-cli study end to end, the real executable through QProcess: a cell's metrics agree with a
// single `hsmc-cli run` of that cell's preset; the outputs do not depend on the thread count; an
// interrupted study resumes to the very bytes of an uninterrupted one; success counts of a case
// whose failures are known beforehand; a bad study file writes nothing.
#include "CsvFile.h"
#include "io/Csv.h"

#include "CliRun.h"
#include "TestFiles.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>
#include <map>

#include <signal.h>

using hsmc::test::readFile;
using hsmc::test::runCli;
using hsmc::test::writeFile;

namespace {

// A study of the paper's Pendubot case over `grid` (or `mc`), `duration` s.
QByteArray study(const QByteArray& form, double duration, double settleWithin, bool perCellSeed = true)
{
    return R"({"schema": "hsmc-lab-study", "schema_version": 1, "name": "test", "base": "pendubot-paper-k1-0.01.json",
               "duration": )" +
           QByteArray::number(duration) + R"(, "success": {"settle_within": )" + QByteArray::number(settleWithin) +
           R"(}, "seed_per_cell": )" + (perCellSeed ? "true" : "false") + ", " + form + "}";
}

// runs.csv as rows of named text fields.
struct Runs {
    QList<QByteArray> header;
    std::vector<QList<QByteArray>> rows;
    [[nodiscard]] int column(const char* name) const { return static_cast<int>(header.indexOf(QByteArray(name))); }
    [[nodiscard]] QByteArray at(std::size_t row, const char* name) const { return rows.at(row).at(column(name)); }
    [[nodiscard]] double number(std::size_t row, const char* name) const
    {
        const QByteArray t = at(row, name);
        return t == "nan" ? NAN : t.toDouble();
    }
};

Runs readRuns(const QString& path)
{
    Runs r;
    const QList<QByteArray> lines = readFile(path).split('\n');
    if (lines.isEmpty()) return r;
    r.header = lines.first().split(',');
    for (qsizetype i = 1; i < lines.size(); ++i)
        if (!lines[i].isEmpty()) r.rows.push_back(lines[i].split(','));
    return r;
}

QStringList filesIn(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files, QDir::Name);
}

void compareFolders(const QString& a, const QString& b)
{
    const QStringList fa = filesIn(a);
    QCOMPARE(filesIn(b), fa);
    QVERIFY(fa.contains("runs.csv"));
    for (const QString& f : fa) QVERIFY2(readFile(a + '/' + f) == readFile(b + '/' + f), qPrintable(f + " differs"));
}

// The whole-plant settling time `hsmc-cli run` prints, s; NaN for "not settled".
double printedSettling(const QByteArray& out)
{
    static const QRegularExpression re(QStringLiteral("settling time of the whole plant \\(positions\\)\\s+(\\S+)"));
    const auto m = re.match(QString::fromUtf8(out));
    if (!m.hasMatch()) return -1.0;
    bool ok = false;
    const double v = m.captured(1).toDouble(&ok);
    return ok ? v : NAN;
}

}  // namespace

class TestCliStudy : public QObject {
    Q_OBJECT
private slots:
    void cellsAgreeWithSingleRuns();
    void outputsDoNotDependOnThreads_data();
    void outputsDoNotDependOnThreads();
    void interruptedStudyResumes();
    void knownFailuresAreCounted();
    void badStudyWritesNothing_data();
    void badStudyWritesNothing();
    void anotherStudysFolderIsLeftAlone();
};

void TestCliStudy::cellsAgreeWithSingleRuns()
{
    QTemporaryDir dir;
    // c1 = 8 makes the Pendubot fall within the first second (a failure), c1 = 5 settles (SPEC's
    // case is c1 = 5.807): both verdicts are compared.
    const QString spec = writeFile(dir, "s.json",
                                   study(R"("grid": {"axes": [{"name": "c1", "from": 5, "to": 8, "points": 2},
                                                                           {"name": "k", "from": 2, "to": 4, "points": 2}]})",
                                         2.0, 2.0));
    const auto r = runCli({"study", spec, "--out", dir.filePath("out")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const Runs runs = readRuns(dir.filePath("out/runs.csv"));
    QCOMPARE(runs.rows.size(), std::size_t{4});
    double largest = 0.0;
    int successes = 0, failures = 0;
    for (std::size_t cell = 0; cell < 4; ++cell) {
        const QString I = QString::number(cell);
        const QString cellDir = dir.filePath("cell" + I);
        const auto c = runCli({"study", spec, "--cell", I, "--out", cellDir});
        QVERIFY2(c.exitCode == 0 || c.exitCode == 3, c.err.constData());
        for (const char* ctl : {"hrsmc", "hrfsmc"}) {
            const QString runCsv = cellDir + "/run-" + ctl + ".csv";
            const auto one =
                runCli({"run", "--preset", cellDir + "/cell-" + I + ".json", "--controller", ctl, "--csv", runCsv});
            QVERIFY2(one.exitCode == 0 || one.exitCode == 3, one.err.constData());
            const auto a = hsmc::test::readTable(cellDir + "/cell-" + I + "-" + ctl + ".csv");
            const auto b = hsmc::test::readTable(runCsv);
            QCOMPARE(a.header, b.header);
            QCOMPARE(a.rows.size(), b.rows.size());
            QVERIFY(!a.rows.empty());
            for (std::size_t i = 0; i < a.rows.size(); ++i)
                for (std::size_t j = 0; j < a.rows[i].size(); ++j) {
                    const double d = std::abs(a.rows[i][j] - b.rows[i][j]);
                    QVERIFY2(d <= 1e-9 || (std::isnan(a.rows[i][j]) && std::isnan(b.rows[i][j])),
                             qPrintable(QString("cell %1 %2 row %3 col %4").arg(I, ctl).arg(i).arg(j)));
                    if (std::isfinite(d)) largest = std::max(largest, d);
                }
            // The study's verdict (through the batch runner) is the single run's.
            const std::string prefix = ctl;
            const bool finished = runs.at(cell, (prefix + ".status").c_str()) == "finished";
            QCOMPARE(finished, one.exitCode == 0);
            const double settling = printedSettling(one.out + one.err);
            QVERIFY(settling != -1.0);
            const double studySettling = runs.number(cell, (prefix + ".settling_time").c_str());
            QCOMPARE(std::isnan(studySettling), std::isnan(settling));
            if (!std::isnan(settling)) QVERIFY(std::abs(studySettling - settling) <= 0.0005);  // printed to 1 ms
            const bool success = finished && !std::isnan(settling) && settling <= 2.0;
            QCOMPARE(runs.at(cell, (prefix + ".success").c_str()) == "1", success);
            (success ? successes : failures)++;
            // Where the trace ends is where the study says the run ended.
            const int t = hsmc::test::numericColumn(b, "t");
            QVERIFY(t >= 0);
            QVERIFY(std::abs(b.rows.back()[static_cast<std::size_t>(t)] -
                             runs.number(cell, (prefix + ".t_end").c_str())) <= 1e-9);
        }
    }
    qInfo("largest difference between a cell's trace and its single run: %g", largest);
    QVERIFY(successes > 0);
    QVERIFY(failures > 0);
}

void TestCliStudy::outputsDoNotDependOnThreads_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::newRow("grid") << study(R"("grid": {"axes": [{"name": "c1", "from": 5, "to": 6.5, "points": 4},
                                                         {"name": "k", "from": 2, "to": 4, "points": 4}]})",
                                   1.5, 1.5);
    QTest::newRow("monte carlo") << study(
        R"("monte_carlo": {"runs": 12, "vary": [{"name": "err.theta1", "distribution": "uniform", "low": -0.1, "high": 0.1},
                                                {"name": "x0.1", "distribution": "normal", "mean": 0.1, "sd": 0.02}]})",
        1.5, 1.5);
}

void TestCliStudy::outputsDoNotDependOnThreads()
{
    QFETCH(QByteArray, json);
    QTemporaryDir dir;
    const QString spec = writeFile(dir, "s.json", json);
    const auto one = runCli({"study", spec, "--out", dir.filePath("t1"), "--threads", "1"});
    QVERIFY2(one.exitCode == 0, one.err.constData());
    const auto two = runCli({"study", spec, "--out", dir.filePath("t2"), "--threads", "2"});
    QVERIFY2(two.exitCode == 0, two.err.constData());
    compareFolders(dir.filePath("t1"), dir.filePath("t2"));
    QVERIFY(!QFile::exists(dir.filePath("t1/runs.partial.csv")));
    QVERIFY(filesIn(dir.filePath("t1")).contains("summary.html"));
    QVERIFY(filesIn(dir.filePath("t1")).contains("study.json"));
}

void TestCliStudy::interruptedStudyResumes()
{
    QTemporaryDir dir;
    // 1024 cells on one thread: long enough to be stopped after its first rows are recorded.
    const QString spec = writeFile(dir, "s.json",
                                   study(R"("grid": {"axes": [{"name": "x0.1", "from": -0.2, "to": 0.2, "points": 32},
                                                                           {"name": "x0.3", "from": -0.2, "to": 0.2, "points": 32}]})",
                                         2.0, 2.0));
    const QString out = dir.filePath("resumed");
    const QString partial = out + "/runs.partial.csv";
    const QStringList args{"study", spec, "--out", out, "--threads", "1"};
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(HSMC_CLI_PATH), args);
    QVERIFY(p.waitForStarted());
    // Two lines of header, then the cells.
    QTRY_VERIFY_WITH_TIMEOUT(readFile(partial).count('\n') > 10, 60'000);
    QCOMPARE(::kill(static_cast<pid_t>(p.processId()), SIGINT), 0);
    QVERIFY(p.waitForFinished(60'000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 130);
    QVERIFY2(p.readAllStandardError().contains("interrupted"), "no word of the interruption");
    QCOMPARE(filesIn(out), QStringList{"runs.partial.csv"});  // no final file yet
    const qsizetype kept = readFile(partial).count('\n') - 2;
    QVERIFY(kept > 0 && kept < 1024);

    const auto again = runCli(args);
    QVERIFY2(again.exitCode == 0, again.err.constData());
    QVERIFY(again.err.contains("resuming"));
    const auto whole = runCli({"study", spec, "--out", dir.filePath("whole"), "--threads", "2"});
    QVERIFY2(whole.exitCode == 0, whole.err.constData());
    compareFolders(out, dir.filePath("whole"));
    QVERIFY(!QFile::exists(partial));
}

void TestCliStudy::knownFailuresAreCounted()
{
    QTemporaryDir dir;
    // The paper's x0 has link 1 at x1(0) = 0.1 rad from upright. A run stops as "fell" once an angle
    // is past the limit, so every cell whose limit is below 0.1 rad fails at once, whatever the
    // controller (the points avoid 0.1 itself).
    const double lo = 0.005, hi = 0.485;
    const int n = 17;
    const QString spec =
        writeFile(dir, "s.json",
                  study(QString(R"("grid": {"axes": [{"name": "angle_limit", "from": %1, "to": %2, "points": %3}]})")
                            .arg(lo)
                            .arg(hi)
                            .arg(n)
                            .toUtf8(),
                        2.0, 2.0, false));
    const auto r = runCli({"study", spec, "--out", dir.filePath("out")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    std::vector<std::size_t> below;
    for (int i = 0; i < n; ++i)
        if (lo + i * (hi - lo) / (n - 1) < 0.1) below.push_back(static_cast<std::size_t>(i));
    QCOMPARE(below.size(), std::size_t{4});  // 0.005, 0.035, 0.065, 0.095

    const Runs runs = readRuns(dir.filePath("out/runs.csv"));
    QCOMPARE(runs.rows.size(), std::size_t(n));
    for (const std::size_t i : below)
        for (const char* col : {"hrsmc", "hrfsmc"}) {
            const std::string c = col;
            QCOMPARE(runs.at(i, (c + ".status").c_str()), QByteArray("fell"));
            QCOMPARE(runs.at(i, (c + ".success").c_str()), QByteArray("0"));
            QVERIFY(runs.number(i, (c + ".t_end").c_str()) < 0.01);  // at once
        }
    const QJsonObject summary = QJsonDocument::fromJson(readFile(dir.filePath("out/summary.json"))).object();
    QCOMPARE(summary["cells"].toInt(), n);
    const QJsonArray success = summary["success"].toArray();
    QCOMPARE(success.size(), 2);
    for (const auto& lane : success) {
        const QJsonObject o = lane.toObject();
        QCOMPARE(o["n"].toInt(), n);
        QVERIFY(o["successes"].toInt() <= n - static_cast<int>(below.size()));
        // The interval holds the rate it was computed from.
        const double rate = o["successes"].toDouble() / n;
        QVERIFY(o["wilson95_low"].toDouble() <= rate && rate <= o["wilson95_high"].toDouble());
        // And the count is runs.csv's.
        int counted = 0;
        const std::string c = o["lane"].toString().toStdString() + ".success";
        for (std::size_t i = 0; i < runs.rows.size(); ++i) counted += runs.at(i, c.c_str()) == "1" ? 1 : 0;
        QCOMPARE(o["successes"].toInt(), counted);
    }
}

void TestCliStudy::badStudyWritesNothing_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("named");
    QTest::newRow("one point") << study(R"("grid": {"axes": [{"name": "c1", "from": 5, "to": 8, "points": 1}]})", 1, 1)
                               << QStringList{} << "grid.axes[0].points";
    QTest::newRow("unknown variable") << study(
                                             R"("grid": {"axes": [{"name": "zeta", "from": 5, "to": 8, "points": 3}]})",
                                             1, 1)
                                      << QStringList{} << "grid.axes[0]: 'zeta'";
    QTest::newRow("unknown field")
        << study(R"("grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]}, "x": 1)", 1, 1) << QStringList{}
        << "unknown field 'x'";
    QTest::newRow("bad metric") << study(R"("grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]})", 1, 1)
                                << QStringList{"--metric", "speed"} << "--metric";
    QTest::newRow("bad threads") << study(R"("grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]})", 1, 1)
                                 << QStringList{"--threads", "0"} << "--threads";
    QTest::newRow("cell out of range") << study(R"("grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]})",
                                                1, 1)
                                       << QStringList{"--cell", "2"} << "--cell";
}

void TestCliStudy::badStudyWritesNothing()
{
    QFETCH(QByteArray, json);
    QFETCH(QStringList, extra);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const QString spec = writeFile(dir, "s.json", json);
    const auto r = runCli(QStringList{"study", spec, "--out", dir.filePath("out")} + extra);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(named), r.err.constData());
    QVERIFY(!QFileInfo::exists(dir.filePath("out")));
}

void TestCliStudy::anotherStudysFolderIsLeftAlone()
{
    QTemporaryDir dir;
    const QString a =
        writeFile(dir, "a.json", study(R"("grid": {"axes": [{"name": "k", "from": 1, "to": 2, "points": 2}]})", 1, 1));
    const QString b =
        writeFile(dir, "b.json", study(R"("grid": {"axes": [{"name": "k", "from": 1, "to": 3, "points": 2}]})", 1, 1));
    const QString out = dir.filePath("out");
    QCOMPARE(runCli({"study", a, "--out", out}).exitCode, 0);
    std::map<QString, QByteArray> before;
    for (const QString& f : filesIn(out)) before[f] = readFile(out + '/' + f);
    const auto r = runCli({"study", b, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("different study"), r.err.constData());
    QCOMPARE(static_cast<std::size_t>(filesIn(out).size()), before.size());
    for (const auto& [f, content] : before) QVERIFY2(readFile(out + '/' + f) == content, qPrintable(f));

    // The same for a folder holding another study's unfinished cells.
    QVERIFY(QDir(out).removeRecursively());
    QVERIFY(QDir().mkpath(out));
    const QByteArray foreign = "# hsmc-lab study cells so far; study sha256 0123\nindex,k\n";
    writeFile(dir, "out/runs.partial.csv", foreign);
    const auto p = runCli({"study", b, "--out", out});
    QCOMPARE(p.exitCode, 2);
    QVERIFY2(p.err.contains("different study"), p.err.constData());
    QCOMPARE(readFile(out + "/runs.partial.csv"), foreign);
    QCOMPARE(filesIn(out), QStringList{"runs.partial.csv"});
}

QTEST_GUILESS_MAIN(TestCliStudy)
#include "tst_cli_study.moc"
