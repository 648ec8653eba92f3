// SPDX-License-Identifier: MIT
// hsmc-cli tune merge, the real executable through QProcess: of three restarts of one tuning
// problem (two nsga2 seeds and a cmaes one) the merge keeps the tuned.json of the restart whose own
// evaluations.csv has the lowest cost; its pareto.csv is non-dominated and holds every point of the
// restarts' fronts that no other front point dominates; a restart folder without its files, or a
// restart of another problem, is refused with nothing written.
#include "CliRun.h"
#include "TestFiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <set>

using hsmc::test::readFile;
using hsmc::test::runCli;

namespace {

struct Table {
    QList<QByteArray> header;
    std::vector<QList<QByteArray>> rows;
    std::vector<QByteArray> lines;
};

Table readTable(const QString& path)
{
    Table t;
    const QList<QByteArray> lines = readFile(path).split('\n');
    t.header = lines.value(0).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i)
        if (!lines[i].isEmpty()) {
            t.rows.push_back(lines[i].split(','));
            t.lines.push_back(lines[i]);
        }
    return t;
}

// The objective columns of a row, from the first objective_ column of the header.
std::vector<double> objectives(const Table& t, std::size_t row)
{
    std::vector<double> v;
    for (qsizetype k = 0; k < t.header.size(); ++k)
        if (t.header[k].startsWith("objective_")) v.push_back(t.rows[row][k].toDouble());
    return v;
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b)
{
    bool better = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] > b[i]) return false;
        better = better || a[i] < b[i];
    }
    return better;
}

// The lowest cost of a restart's evaluations.
double bestCost(const QString& dir)
{
    const Table t = readTable(dir + "/evaluations.csv");
    const qsizetype c = t.header.indexOf("cost");
    double best = std::numeric_limits<double>::infinity();
    for (const auto& r : t.rows) best = std::min(best, r[c].toDouble());
    return best;
}

struct Restart {
    const char* algorithm;
    const char* seed;
    const char* budget;
};

QStringList tuneArgs(const Restart& r, const QString& out, const char* cost = "settling_time=1,chattering=1")
{
    return {"tune",   "--plant", "pendubot", "--algorithm", r.algorithm, "--seed", r.seed, "--budget",
            r.budget, "--cost",  cost,       "--duration",  "2",         "--out",  out};
}

}  // namespace

class TestCliTuneMerge : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void keepsTheBestRestart();
    void mergedFrontIsTheUnionsNonDominatedPoints();
    void restartWithoutItsFilesIsNamed();
    void anotherProblemIsRefused();

private:
    QTemporaryDir dir_;
    QStringList restarts_;
    QString merged_;
};

void TestCliTuneMerge::initTestCase()
{
    const std::vector<Restart> runs{{"nsga2", "1", "48"}, {"nsga2", "2", "48"}, {"cmaes", "3", "30"}};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const QString out = dir_.filePath(QStringLiteral("restarts/%1").arg(i));
        const auto r = runCli(tuneArgs(runs[i], out));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        restarts_ << out;
    }
    merged_ = dir_.filePath("merged");
    const auto m = runCli(QStringList{"tune", "merge"} + restarts_ + QStringList{"--out", merged_});
    QVERIFY2(m.exitCode == 0, m.err.constData());
}

void TestCliTuneMerge::keepsTheBestRestart()
{
    std::size_t best = 0;
    for (qsizetype i = 1; i < restarts_.size(); ++i)
        if (bestCost(restarts_[i]) < bestCost(restarts_[static_cast<qsizetype>(best)])) best = i;
    qInfo("best costs of the restarts: %g, %g, %g", bestCost(restarts_[0]), bestCost(restarts_[1]),
          bestCost(restarts_[2]));
    const QByteArray tuned = readFile(merged_ + "/tuned.json");
    QVERIFY(!tuned.isEmpty());
    QCOMPARE(tuned, readFile(restarts_[static_cast<qsizetype>(best)] + "/tuned.json"));

    // restarts.csv: the seeds and algorithms the restarts were run with, and their best costs.
    const Table t = readTable(merged_ + "/restarts.csv");
    QCOMPARE(t.header, (QList<QByteArray>{"dir", "seed", "algorithm", "evaluations", "best_cost"}));
    QCOMPARE(t.rows.size(), std::size_t{3});
    const QList<QByteArray> seeds{"1", "2", "3"}, algorithms{"nsga2", "nsga2", "cmaes"};
    for (std::size_t i = 0; i < 3; ++i) {
        QCOMPARE(t.rows[i][1], seeds[static_cast<qsizetype>(i)]);
        QCOMPARE(t.rows[i][2], algorithms[static_cast<qsizetype>(i)]);
        QCOMPARE(t.rows[i][4].toDouble(), bestCost(restarts_[static_cast<qsizetype>(i)]));
        QCOMPARE(
            t.rows[i][3].toULongLong(),
            static_cast<qulonglong>(readTable(restarts_[static_cast<qsizetype>(i)] + "/evaluations.csv").rows.size()));
    }
    QVERIFY(QFileInfo::exists(merged_ + "/report.md"));
}

void TestCliTuneMerge::mergedFrontIsTheUnionsNonDominatedPoints()
{
    // The union of the two nsga2 fronts (the cmaes restart has none).
    std::vector<std::vector<double>> points;
    std::vector<QByteArray> lines;
    for (const QString& r : restarts_) {
        if (!QFileInfo::exists(r + "/pareto.csv")) continue;
        const Table t = readTable(r + "/pareto.csv");
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            points.push_back(objectives(t, i));
            lines.push_back(r.toUtf8() + ',' + t.lines[i]);
        }
    }
    QVERIFY(points.size() >= 2);
    std::set<QByteArray> expected;
    for (std::size_t i = 0; i < points.size(); ++i) {
        bool dominated = false;
        for (std::size_t j = 0; j < points.size(); ++j) dominated = dominated || dominates(points[j], points[i]);
        if (!dominated) expected.insert(lines[i]);
    }
    const Table m = readTable(merged_ + "/pareto.csv");
    QCOMPARE(m.header.value(0), QByteArray("restart"));
    std::set<QByteArray> got(m.lines.begin(), m.lines.end());
    QCOMPARE(got.size(), m.lines.size());
    QCOMPARE(got, expected);
    qInfo("merged front: %zu of the %zu points of the restarts' fronts", got.size(), points.size());
    for (std::size_t i = 0; i < m.rows.size(); ++i)
        for (std::size_t j = 0; j < m.rows.size(); ++j) QVERIFY(!dominates(objectives(m, j), objectives(m, i)));
}

void TestCliTuneMerge::restartWithoutItsFilesIsNamed()
{
    QTemporaryDir dir;
    const QString broken = dir.filePath("restarts/1");
    QVERIFY(QDir().mkpath(broken));
    QVERIFY(QFile::copy(restarts_[0] + "/tuned.json", broken + "/tuned.json"));
    const QString out = dir.filePath("merged");
    const auto m = runCli({"tune", "merge", restarts_[0], broken, "--out", out});
    QVERIFY(m.exitCode != 0);
    QVERIFY2(m.err.contains(broken.toUtf8()) && m.err.contains("evaluations.csv"), m.err.constData());
    QVERIFY(!QFileInfo::exists(out));
}

void TestCliTuneMerge::anotherProblemIsRefused()
{
    QTemporaryDir dir;
    const QString other = dir.filePath("other");
    const auto r = runCli(tuneArgs({"cmaes", "4", "20"}, other, "iae=1,chattering=0.001"));
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString out = dir.filePath("merged");
    const auto m = runCli({"tune", "merge", restarts_[0], other, "--out", out});
    QCOMPARE(m.exitCode, 2);
    QVERIFY2(m.err.contains("different problems"), m.err.constData());
    QVERIFY(!QFileInfo::exists(out));
}

QTEST_GUILESS_MAIN(TestCliTuneMerge)
#include "tst_cli_tune_merge.moc"
