// SPDX-License-Identifier: MIT
// `hsmc-cli tune --controller both`: HRSMC and HRFSMC tuned together with shared surfaces.
//  - tuned.json (and every Pareto point's preset) holds both lanes with equal c, lambda and k, and
//    each lane's own switching parameter (eta, k1) as the best evaluation has it;
//  - with only shared free parameters on the nominal case, an evaluation's cost is the mean of the
//    two controllers' costs at that point, each measured here by a plain `hsmc-cli run`;
//  - the same seed gives the same files on 1 and 2 threads.
#include "CliRun.h"
#include "TestFiles.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

using hsmc::test::readFile;
using Result = hsmc::test::CliResult;

Result runCli(const QStringList& args)
{
    return hsmc::test::runCli(args, 120'000);
}

QStringList both(const QString& out, const QString& free, const QString& budget)
{
    return {"tune",     "--plant",    "pendubot", "--controller", "both", "--free", free, "--cost",
            "iae_x1=1", "--duration", "1.5",      "--budget",     budget, "--out",  out};
}

struct Csv {
    QList<QByteArray> header;
    std::vector<QList<QByteArray>> rows;
    [[nodiscard]] QByteArray at(std::size_t row, const char* column) const
    {
        const qsizetype c = header.indexOf(column);
        return c < 0 ? QByteArray() : rows[row].value(c);
    }
};

Csv readCsv(const QString& path)
{
    Csv c;
    const QList<QByteArray> lines = readFile(path).trimmed().split('\n');
    c.header = lines.value(0).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i) c.rows.push_back(lines[i].split(','));
    return c;
}

QJsonObject lane(const QString& presetPath, const QString& controller)
{
    const QJsonArray lanes = QJsonDocument::fromJson(readFile(presetPath)).object().value("lanes").toArray();
    for (const QJsonValue& l : lanes)
        if (l.toObject().value("controller").toString() == controller) return l.toObject();
    return {};
}

// The two lanes of a preset share c, lambda and k (and their values are real numbers).
void checkShared(const QString& presetPath)
{
    const QJsonObject a = lane(presetPath, "hrsmc"), b = lane(presetPath, "hrfsmc");
    QVERIFY2(!a.isEmpty() && !b.isEmpty(), qPrintable(presetPath));
    for (const char* key : {"c", "lambda", "k"}) {
        QVERIFY2(a.contains(key), key);
        QCOMPARE(a.value(key), b.value(key));
    }
}

// ∫|x1| dt that `hsmc-cli run` prints: the first state row's last column.
double iaeX1(const QByteArray& out)
{
    const QList<QByteArray> rows = out.split('\n');
    return rows.size() > 2 ? rows[2].simplified().split(' ').last().toDouble() : NAN;
}

}  // namespace

class TestCliTuneBoth : public QObject {
    Q_OBJECT
private slots:
    void lanesShareTheSurfaces()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        QStringList args = both(out, "c1,c2,lambda1,k,eta,k1", "32");
        args << "--robust"
             << "2";
        Result r = runCli(args);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        checkShared(out + "/tuned.json");
        // The best evaluation's values are in their lanes: shared ones in both, eta in HRSMC's, k1 in HRFSMC's.
        const Csv e = readCsv(out + "/evaluations.csv");
        std::size_t best = 0;
        for (std::size_t i = 1; i < e.rows.size(); ++i)
            if (e.at(i, "cost").toDouble() < e.at(best, "cost").toDouble()) best = i;
        const QJsonObject a = lane(out + "/tuned.json", "hrsmc"), b = lane(out + "/tuned.json", "hrfsmc");
        QCOMPARE(a.value("c").toArray()[0].toDouble(), e.at(best, "c1").toDouble());
        QCOMPARE(b.value("k").toDouble(), e.at(best, "k").toDouble());
        QCOMPARE(a.value("eta").toDouble(), e.at(best, "eta").toDouble());
        QCOMPARE(b.value("fuzzy").toObject().value("k1").toDouble(), e.at(best, "k1").toDouble());
        // The combined cost is the mean of the lanes' costs, in every evaluation.
        for (std::size_t i = 0; i < e.rows.size(); ++i) {
            const double mean = 0.5 * (e.at(i, "cost_hrsmc").toDouble() + e.at(i, "cost_hrfsmc").toDouble());
            QVERIFY(std::abs(e.at(i, "cost").toDouble() - mean) <= 1e-12 * std::max(1.0, mean));
        }

        // NSGA-II: every point of the front shares them too.
        const QString multi = dir.filePath("multi");
        args = both(multi, "c1:3:7,k,eta,k1", "32");
        args[args.indexOf("iae_x1=1")] = "settling_time=1,chattering=1";
        args << "--algorithm"
             << "nsga2";
        r = runCli(args);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const Csv front = readCsv(multi + "/pareto.csv");
        QVERIFY(!front.rows.empty());
        for (std::size_t i = 0; i < front.rows.size(); ++i) checkShared(multi + "/" + front.at(i, "preset"));
    }

    void costIsTheMeanOfTheTwoControllersRuns()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        const Result r = runCli(both(out, "c1:3:7,k", "16"));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const Csv e = readCsv(out + "/evaluations.csv");
        QCOMPARE(e.rows.size(), std::size_t{16});
        bool lanesDiffer = false;
        for (const std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{15}}) {
            const QString gains = "c1=" + e.at(i, "c1") + ",k=" + e.at(i, "k");
            double iae[2] = {NAN, NAN};
            int l = 0;
            for (const char* controller : {"hrsmc", "hrfsmc"}) {
                const Result run = runCli({"run", "--preset", out + "/tuned.json", "--controller", controller,
                                           "--gains", gains, "--csv", dir.filePath("trace.csv")});
                QVERIFY2(run.exitCode == 0, run.err.constData());
                iae[l++] = iaeX1(run.out);
            }
            // The printed IAE has five decimals: the mean is good to half a unit of the last.
            const double mean = 0.5 * (iae[0] + iae[1]);
            const double cost = e.at(i, "cost").toDouble();
            QVERIFY2(
                std::abs(cost - mean) <= 0.5e-5 + 1e-12,
                qPrintable(QString("evaluation %1: cost %2, runs %3 and %4").arg(i).arg(cost).arg(iae[0]).arg(iae[1])));
            lanesDiffer = lanesDiffer || std::abs(iae[0] - iae[1]) > 1e-4;
        }
        // The two controllers measure differently, so the mean is neither lane's cost alone.
        QVERIFY(lanesDiffer);
    }

    void sameSeedSameFilesOnOneAndTwoThreads()
    {
        QTemporaryDir dir;
        for (const char* threads : {"1", "2"}) {
            QStringList args = both(dir.filePath(threads), "c1,k,eta,k1", "32");
            args << "--robust"
                 << "3"
                 << "--threads" << threads;
            QCOMPARE(runCli(args).exitCode, 0);
        }
        const QByteArray e1 = readFile(dir.filePath("1/evaluations.csv"));
        QVERIFY(e1.contains("cost_hrfsmc"));
        QCOMPARE(e1, readFile(dir.filePath("2/evaluations.csv")));
        QCOMPARE(readFile(dir.filePath("1/tuned.json")), readFile(dir.filePath("2/tuned.json")));
    }

    void aControllerNoneReadsIsRefused()
    {
        QTemporaryDir dir;
        const Result r = runCli({"tune", "--controller", "all", "--out", dir.filePath("t")});
        QCOMPARE(r.exitCode, 2);
        // The message lists every controller, then "or both".
        QVERIFY2(r.err.contains("hrsmc, hrfsmc, lqr, smc, super-twisting or both"), r.err.constData());
        QVERIFY(!QFile::exists(dir.filePath("t")));
    }
};

QTEST_GUILESS_MAIN(TestCliTuneBoth)
#include "tst_cli_tune_both.moc"
