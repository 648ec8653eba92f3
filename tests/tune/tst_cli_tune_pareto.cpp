// SPDX-License-Identifier: MIT
// Every point of an nsga2 front as a preset: `hsmc-cli tune --algorithm nsga2` names a preset per
// point in pareto.csv, `hsmc-cli tune export DIR --point I --out FILE` writes point I, and
// `hsmc-cli run` of that file measures the point's two objectives as pareto.csv states them (the
// nominal case, so one run is the whole evaluation). The measure is the run's printed summary,
// not the tuner's numbers. A point off the front is exit 2 and writes nothing.
#include "CliRun.h"
#include "TestFiles.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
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

constexpr double kDuration = 1.5;

// A line of `hsmc-cli run`'s summary: "<label>   <number> <unit>"; "not settled" is the run's
// duration, as the tuner counts it (hsmc-cli tune --help). NaN when the label is missing.
double summaryValue(const QByteArray& out, const QString& label)
{
    const QRegularExpression re("^" + QRegularExpression::escape(label) + "\\s+(\\S+( settled)?)",
                                QRegularExpression::MultilineOption);
    const auto m = re.match(QString::fromUtf8(out));
    if (!m.hasMatch()) return NAN;
    if (m.captured(1) == "not settled") return kDuration;
    bool ok = false;
    const double v = m.captured(1).toDouble(&ok);
    return ok ? v : NAN;
}

}  // namespace

class TestCliTunePareto : public QObject {
    Q_OBJECT
private slots:
    void everyPointsPresetReproducesItsObjectives()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("t");
        Result r = runCli({"tune", "--plant", "pendubot", "--controller", "hrsmc", "--free", "c1:3:7,k", "--cost",
                           "settling_time=1,u2=1", "--algorithm", "nsga2", "--duration", "1.5", "--budget", "48",
                           "--out", out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> lines = readFile(out + "/pareto.csv").trimmed().split('\n');
        QVERIFY(lines.size() >= 3);  // a header and a front of two points at least
        const QList<QByteArray> header = lines[0].split(',');
        const qsizetype rank = header.indexOf("rank"), preset = header.indexOf("preset");
        const qsizetype settling = header.indexOf("objective_settling_time"), u2 = header.indexOf("objective_u2");
        QVERIFY(rank == 0 && preset > 0 && settling > 0 && u2 > 0);
        for (qsizetype i = 1; i < lines.size(); ++i) {
            const QList<QByteArray> row = lines[i].split(',');
            QCOMPARE(row[rank].toLongLong(), i);
            QCOMPARE(row[preset], QByteArray("pareto/point-") + QByteArray::number(i).rightJustified(3, '0') + ".json");
            QVERIFY(QFile::exists(out + "/" + row[preset]));
            const QString file = dir.filePath(QString("p%1.json").arg(i));
            r = runCli({"tune", "export", out, "--point", QString::number(i), "--out", file});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            r = runCli({"run", "--preset", file, "--controller", "hrsmc", "--csv", dir.filePath("trace.csv")});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            // The summary prints the settling time to 1 ms and ∫u² to six significant digits.
            const double ts = summaryValue(r.out, "settling time of the whole plant (positions)");
            const double energy = summaryValue(r.out, "integral of u^2");
            const double wantTs = row[settling].toDouble(), wantU2 = row[u2].toDouble();
            QVERIFY2(std::abs(ts - wantTs) <= 0.5e-3 + 1e-12,
                     qPrintable(QString("point %1: settling %2 vs %3").arg(i).arg(ts).arg(wantTs)));
            QVERIFY2(std::abs(energy - wantU2) <= 5e-6 * std::abs(wantU2),
                     qPrintable(QString("point %1: u2 %2 vs %3").arg(i).arg(energy).arg(wantU2)));
        }
        // Distinct points of a front differ in an objective: the check above compares real numbers.
        QVERIFY(lines[1].split(',')[u2] != lines.last().split(',')[u2]);

        // A point off the front: exit 2, the message names the range, nothing written.
        const QString none = dir.filePath("none.json");
        for (const QString& bad : {QString("0"), QString::number(lines.size()), QString("x")}) {
            r = runCli({"tune", "export", out, "--point", bad, "--out", none});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains("has points 1 … " + QByteArray::number(lines.size() - 1)), r.err.constData());
            QVERIFY(!QFile::exists(none));
        }
        // A single-objective tuning has no front to export from.
        const QString single = dir.filePath("single");
        QCOMPARE(runCli({"tune", "--plant", "pendubot", "--controller", "hrsmc", "--free", "c1:3:7", "--cost",
                         "iae_x1=1", "--duration", "1.5", "--budget", "16", "--out", single})
                     .exitCode,
                 0);
        r = runCli({"tune", "export", single, "--point", "1", "--out", none});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("no pareto.csv"), r.err.constData());
        QVERIFY(!QFile::exists(none));
    }
};

QTEST_GUILESS_MAIN(TestCliTunePareto)
#include "tst_cli_tune_pareto.moc"
