// SPDX-License-Identifier: MIT
// The tuned gains against the paper's on draws the tuner never saw, measured by the product's own
// study runs and not by the tuner's numbers: `hsmc-cli tune` robustly (8 draws of ±10 % model
// errors), then a Monte-Carlo study file of 16 held-out draws (another seed, the same kind of model
// errors) once with tuned.json as its base and once with the paper's preset, each run by
// `hsmc-cli study`. The test computes the cost itself from runs.csv's metric columns with the
// tuning's weights — IAE + 0.001 × chattering per finished run, 10 000 × (2 − t_end/T) for a fall,
// averaged over the draws (the rule hsmc-cli tune --help states) — and the tuned cost must be the
// lower. The report's held-out row of the tuned gains is the same number: it comes from the study
// file the tuner writes beside it, run here by `hsmc-cli study` too.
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
    return hsmc::test::runCli(args, 300'000);
}

constexpr double kDuration = 3.0;
constexpr double kChatteringWeight = 0.001;
constexpr double kPenalty = 1e4;

// A held-out Monte-Carlo study of the pendubot's five model parameters, ±10 % uniform, seed 4242
// (the tuning's draws come from seed 1), each draw with its own disturbance sequence.
QByteArray heldOutStudy(const QString& base)
{
    QByteArray vary;
    for (int i = 1; i <= 5; ++i)
        vary += QByteArray(i > 1 ? "," : "") + "{\"name\": \"err.theta" + QByteArray::number(i) +
                "\", \"distribution\": \"uniform\", \"low\": -0.1, \"high\": 0.1}";
    return "{\"schema\": \"hsmc-lab-study\", \"schema_version\": 1, \"name\": \"held out\", \"base\": \"" +
           base.toUtf8() + "\", \"duration\": 3, \"monte_carlo\": {\"runs\": 16, \"vary\": [" + vary +
           "]}, \"seed\": 4242, \"seed_per_cell\": true}";
}

struct StudyCost {
    double cost = NAN;
    int draws = 0;
    int falls = 0;
};

// The cost of the hrsmc lane of a runs.csv, computed here from its columns.
StudyCost costOf(const QString& runsCsv)
{
    const QList<QByteArray> lines = readFile(runsCsv).trimmed().split('\n');
    const QList<QByteArray> h = lines.value(0).split(',');
    const qsizetype status = h.indexOf("hrsmc.status"), tEnd = h.indexOf("hrsmc.t_end");
    const qsizetype iae = h.indexOf("hrsmc.iae"), chattering = h.indexOf("hrsmc.chattering");
    StudyCost c;
    if (status < 0 || tEnd < 0 || iae < 0 || chattering < 0) return c;
    double sum = 0.0;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> f = lines[i].split(',');
        if (f[status] == "finished") {
            sum += f[iae].toDouble() + kChatteringWeight * f[chattering].toDouble();
        } else {
            ++c.falls;
            sum += kPenalty * (2.0 - std::clamp(f[tEnd].toDouble() / kDuration, 0.0, 1.0));
        }
        ++c.draws;
    }
    c.cost = c.draws > 0 ? sum / c.draws : NAN;
    return c;
}

StudyCost runStudy(const QString& studyFile, const QString& out)
{
    const Result r = runCli({"study", studyFile, "--out", out});
    if (r.exitCode != 0) qWarning("%s", r.err.constData());
    return r.exitCode == 0 ? costOf(out + "/runs.csv") : StudyCost{};
}

}  // namespace

class TestCliTuneHeldOut : public QObject {
    Q_OBJECT
private slots:
    void tunedBeatsThePaperOnHeldOutDraws()
    {
        QTemporaryDir dir;
        const QString tuned = dir.filePath("tuned");
        const Result r =
            runCli({"tune", "--plant", "pendubot", "--controller", "hrsmc", "--robust", "8", "--cost",
                    "iae=1,chattering=0.001", "--duration", "3", "--budget", "200", "--seed", "1", "--out", tuned});
        QVERIFY2(r.exitCode == 0, r.err.constData());

        // tuned.json as the base (a path relative to the study file), and the paper's built-in preset.
        const QString tunedStudy = hsmc::test::writeFile(dir, "tuned/heldout-test.json", heldOutStudy("tuned.json"));
        const QString paperStudy =
            hsmc::test::writeFile(dir, "paper.json", heldOutStudy("pendubot-paper-k1-0.01.json"));
        const StudyCost t = runStudy(tunedStudy, dir.filePath("study-tuned"));
        const StudyCost p = runStudy(paperStudy, dir.filePath("study-paper"));
        QCOMPARE(t.draws, 16);
        QCOMPARE(p.draws, 16);
        qInfo("held-out cost (16 draws): tuned %.6g (%d falls), the paper's %.6g (%d falls)", t.cost, t.falls, p.cost,
              p.falls);
        QVERIFY(std::isfinite(t.cost) && std::isfinite(p.cost));
        QVERIFY2(t.cost < p.cost, qPrintable(QString("tuned %1 vs the paper's %2").arg(t.cost).arg(p.cost)));

        // report.md's held-out row of the tuned gains is what hsmc-cli study measures on the study
        // file written beside it (its six significant digits).
        const StudyCost beside = runStudy(tuned + "/heldout-tuned.json", dir.filePath("study-beside"));
        QCOMPARE(beside.draws, 16);
        const QString report = QString::fromUtf8(readFile(tuned + "/report.md"));
        const QString heldOut = report.mid(report.indexOf("## On held-out draws"));
        QVERIFY(heldOut.contains("Measured by the study runner"));
        const auto m =
            QRegularExpression("^\\| tuned \\| (\\S+) \\|", QRegularExpression::MultilineOption).match(heldOut);
        QVERIFY2(m.hasMatch(), qPrintable(heldOut));
        const double reported = m.captured(1).toDouble();
        QVERIFY2(std::abs(reported - beside.cost) <= 5e-6 * beside.cost,
                 qPrintable(QString("report %1 vs study %2").arg(reported).arg(beside.cost)));
    }
};

QTEST_GUILESS_MAIN(TestCliTuneHeldOut)
#include "tst_cli_tune_heldout.moc"
