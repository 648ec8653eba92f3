// SPDX-License-Identifier: MIT
// `hsmc-cli tune` end to end through QProcess: bad options are exit 2 with a message naming the
// option and write nothing; a small tuning writes its four files, and the tuned preset, run by
// `hsmc-cli run`, measures the cost the tuner reported; the same seed gives the same record on 1
// and 2 threads; nsga2 writes its front; Ctrl+C stops the tuning and keeps the best so far; with
// the GUI built, the convergence plot (and for nsga2 the Pareto plot) as PNG and SVG, linked from
// the report.
#include "CliRun.h"
#include "TestFiles.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSize>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

namespace {

using hsmc::test::readFile;
using Result = hsmc::test::CliResult;

Result runCli(const QStringList& args)
{
    return hsmc::test::runCli(args, 120'000);
}

// A quick nominal tuning of c1 alone on a 1.5 s run of HRSMC.
QStringList quick(const QString& out)
{
    return {"tune",     "--plant",    "pendubot", "--controller", "hrsmc", "--free", "c1:3:7", "--cost",
            "iae_x1=1", "--duration", "1.5",      "--budget",     "32",    "--out",  out};
}

#ifdef HSMC_CLI_HAS_FIGURES
// A PNG's signature and its IHDR chunk's width × height (big-endian, bytes 16–23).
QSize pngSize(const QByteArray& png)
{
    if (png.size() < 24 || !png.startsWith("\x89PNG\r\n\x1a\n") || png.mid(12, 4) != "IHDR") return {};
    const auto be = [&](int at) {
        quint32 v = 0;
        for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
        return static_cast<int>(v);
    };
    return {be(16), be(20)};
}
#endif

}  // namespace

class TestCliTune : public QObject {
    Q_OBJECT
private slots:
    void badOptionsAreExit2_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("algorithm") << QStringList{"--algorithm", "ga"} << "--algorithm";
        QTest::newRow("metric") << QStringList{"--cost", "overshoot=1"} << "unknown metric";
        QTest::newRow("weight") << QStringList{"--cost", "iae=-1"} << "must be > 0";
        QTest::newRow("c1 past c10") << QStringList{"--free", "c1:1:70"} << "c10";
        QTest::newRow("lambda1 across") << QStringList{"--free", "lambda1:1.5:2.0"} << "singular";
        QTest::newRow("not read") << QStringList{"--controller", "hrsmc", "--free", "k1"} << "does not read";
        QTest::newRow("unknown") << QStringList{"--free", "gamma"} << "not a controller parameter";
        QTest::newRow("range") << QStringList{"--free", "c1:5"} << "NAME:LO:HI";
        QTest::newRow("nsga2 one term") << QStringList{"--algorithm", "nsga2", "--cost", "iae=1"} << "two";
        QTest::newRow("budget") << QStringList{"--budget", "5"} << "too small";
        QTest::newRow("robust") << QStringList{"--robust", "-1"} << "--robust";
        QTest::newRow("aggregate") << QStringList{"--aggregate", "median"} << "--aggregate";
        QTest::newRow("both bases") << QStringList{"--plant", "pendubot", "--preset", "x.json"} << "together";
        QTest::newRow("vary name") << QStringList{"--robust", "2", "--vary", "err.zz:-0.1:0.1"} << "--vary";
        QTest::newRow("vary range") << QStringList{"--robust", "2", "--vary", "err.theta1:0.1:-0.1"} << "uniform range";
        QTest::newRow("vary nominal") << QStringList{"--vary", "err.theta1:-0.1:0.1"} << "--robust";
        QTest::newRow("no out") << QStringList{"--no-out"} << "--out";
    }
    void badOptionsAreExit2()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        QStringList all{"tune"};
        all << args;
        if (!args.contains("--no-out"))
            all << "--out" << out;
        else
            all.removeAll("--no-out");
        const Result r = runCli(all);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
        QVERIFY(!QFileInfo::exists(out));
    }

    void tunedPresetMeasuresTheReportedCost()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        Result r = runCli(quick(out));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        for (const char* f : {"tuned.json", "evaluations.csv", "report.md"}) QVERIFY(QFile::exists(out + "/" + f));
        QVERIFY(!QFile::exists(out + "/pareto.csv"));
        // The lowest cost of the record.
        const QList<QByteArray> lines = readFile(out + "/evaluations.csv").trimmed().split('\n');
        QCOMPARE(lines.size(), 33);  // a header and 32 evaluations (population 8 × 4)
        const qsizetype costColumn = lines[0].split(',').indexOf("cost");
        QVERIFY(costColumn > 0);
        double best = INFINITY;
        for (qsizetype i = 1; i < lines.size(); ++i) best = std::min(best, lines[i].split(',')[costColumn].toDouble());
        // hsmc-cli run of the tuned preset prints ∫|x1| dt in the first state row's last column.
        r = runCli({"run", "--preset", out + "/tuned.json", "--controller", "hrsmc", "--csv", dir.filePath("x.csv")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> rows = r.out.split('\n');
        QVERIFY(rows.size() > 2);
        const double iae = rows[2].simplified().split(' ').last().toDouble();
        QVERIFY2(std::abs(iae - best) <= 0.5e-5, qPrintable(QString("%1 vs %2").arg(iae).arg(best)));
    }

    void sameSeedSameRecordOnOneAndTwoThreads()
    {
        QTemporaryDir dir;
        QStringList a = quick(dir.filePath("a"));
        a << "--robust"
          << "3"
          << "--threads"
          << "1";
        QStringList b = quick(dir.filePath("b"));
        b << "--robust"
          << "3"
          << "--threads"
          << "2";
        QCOMPARE(runCli(a).exitCode, 0);
        QCOMPARE(runCli(b).exitCode, 0);
        const QByteArray ea = readFile(dir.filePath("a/evaluations.csv"));
        QVERIFY(!ea.isEmpty());
        QCOMPARE(ea, readFile(dir.filePath("b/evaluations.csv")));
        QCOMPARE(readFile(dir.filePath("a/tuned.json")), readFile(dir.filePath("b/tuned.json")));
    }

    void nsga2WritesItsFront()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        QStringList args = quick(out);
        args[args.indexOf("iae_x1=1")] = "settling_time=1,chattering=1";
        args << "--algorithm"
             << "nsga2";
        const Result r = runCli(args);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> lines = readFile(out + "/pareto.csv").trimmed().split('\n');
        QVERIFY(lines.size() >= 2);
        QVERIFY(lines[0].startsWith("rank,evaluation,c1,cost"));
    }

#ifdef HSMC_CLI_HAS_FIGURES
    void figuresAreWrittenAndLinked()
    {
        QTemporaryDir dir;
        const QString single = dir.filePath("single");
        QCOMPARE(runCli(quick(single)).exitCode, 0);
        QCOMPARE(pngSize(readFile(single + "/convergence.png")), QSize(1800, 650));
        const QByteArray svg = readFile(single + "/convergence.svg");
        QVERIFY(svg.contains("<svg") && svg.contains("</svg>"));
        QVERIFY(!QFile::exists(single + "/pareto.png"));  // one objective: no front
        const QByteArray report = readFile(single + "/report.md");
        QVERIFY(report.contains("](convergence.png)"));
        QVERIFY(!report.contains("](pareto.png)"));

        const QString multi = dir.filePath("multi");
        QStringList args = quick(multi);
        args[args.indexOf("iae_x1=1")] = "settling_time=1,chattering=1";
        args << "--algorithm"
             << "nsga2";
        QCOMPARE(runCli(args).exitCode, 0);
        QCOMPARE(pngSize(readFile(multi + "/pareto.png")), QSize(1200, 900));
        QVERIFY(readFile(multi + "/pareto.svg").contains("</svg>"));
        QVERIFY(readFile(multi + "/report.md").contains("](pareto.png)"));
    }
#endif

    void interruptKeepsTheBestSoFar()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        QStringList args = quick(out);
        args[args.indexOf("32")] = "100000";
        QProcess p;
        p.start(QStringLiteral(HSMC_CLI_PATH), args);
        QVERIFY(p.waitForStarted());
        p.setReadChannel(QProcess::StandardError);
        // After the first progress line (an evaluation batch finished), interrupt as Ctrl+C does.
        while (!p.readAllStandardError().contains("evaluations")) QVERIFY(p.waitForReadyRead(60'000));
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(QFile::exists(out + "/tuned.json"));
        const QList<QByteArray> lines = readFile(out + "/evaluations.csv").trimmed().split('\n');
        QVERIFY(lines.size() > 1 && lines.size() < 100001);
        QVERIFY(readFile(out + "/report.md").contains("stopped by the user"));
    }
};

QTEST_GUILESS_MAIN(TestCliTune)
#include "tst_cli_tune.moc"
