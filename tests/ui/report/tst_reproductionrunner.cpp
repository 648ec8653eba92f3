// SPDX-License-Identifier: MIT
// ReproductionRunner on shortened runs: a run that succeeds writes every file, readable, in the
// order stated; a cancel gives a cancelled result and no report; an output folder that cannot be
// made gives a failed result naming it; one figure is drawn per event-loop turn. No timing
// assertions.
#include "ReproductionRunner.h"

#include "io/Csv.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPointer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QTimer>
#include <QXmlStreamReader>
#include <QtTest>

#include <cmath>
#include <memory>
#include <sstream>

using namespace hsmc;
using report::ReproductionResult;
using report::ReproductionRunner;

namespace {

constexpr int kWaitMs = 300000;  // a slow sanitizer build; a normal one needs seconds

report::ReproduceOptions quick(const QString& outDir, double scale = 0.05)
{
    report::ReproduceOptions o;
    o.outDir = outDir;
    o.durationScale = scale;
    o.figureSize = {320, 200, 72.0};
    o.svg = false;
    return o;
}

ReproductionResult resultOf(const QSignalSpy& spy)
{
    return spy.first().first().value<ReproductionResult>();
}

// Whether the image has a pixel within 12 of the colour on each channel.
bool hasColour(const QImage& img, QRgb want)
{
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QRgb c = img.pixel(x, y);
            if (qAbs(qRed(c) - qRed(want)) < 12 && qAbs(qGreen(c) - qGreen(want)) < 12 &&
                qAbs(qBlue(c) - qBlue(want)) < 12)
                return true;
        }
    return false;
}

QString readText(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

}  // namespace

class TestReproductionRunner : public QObject {
    Q_OBJECT

private slots:
    void writesEveryFile()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        report::ReproduceOptions o;
        o.outDir = tmp.filePath("out/nested");  // created on the way
        o.durationScale = 0.2;                  // Pendubot 1 s, double pendulum 1.2 s
        o.figureSize = {640, 300, 96.0};
        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        int calls = 0, lastDone = 0, lastTotal = 0;
        bool stepsByOne = true;
        connect(&runner, &ReproductionRunner::progress, this, [&](int done, int total, const QString&) {
            ++calls;
            stepsByOne = stepsByOne && done == lastDone + 1;
            lastDone = done;
            lastTotal = total;
        });
        QVERIFY(runner.start(o));
        QVERIFY(runner.isRunning());
        QVERIFY(finished.wait(kWaitMs));
        const ReproductionResult r = resultOf(finished);
        QVERIFY2(r.succeeded(), qPrintable(r.message));
        QVERIFY(!runner.isRunning());
        // 8 simulations drawn, 2 settings × 5 seeds × 4 and 12 grid points × 5 seeds × 4 judged
        // (metrics only), 8 traces, 32 figures, claims.json, the report.
        QCOMPARE(lastTotal, 8 + 40 + 240 + 8 + 32 + 1 + 1);
        QCOMPARE(calls, lastTotal);
        QCOMPARE(lastDone, lastTotal);
        QVERIFY(stepsByOne);

        const QStringList expected = report::expectedFiles(o);
        QCOMPARE(expected.size(), 2 * (4 + 16 * 2) + 3);
        QCOMPARE(r.files, expected);
        const QDir out(o.outDir);
        for (const QString& f : expected) QVERIFY2(QFile::exists(out.filePath(f)), qPrintable(f));
        QCOMPARE(r.reportPath, out.filePath("report.md"));
        QCOMPARE(r.htmlReportPath, out.filePath("report.html"));
        QCOMPARE(r.outDir, o.outDir);

        int pngs = 0, svgs = 0, csvs = 0;
        const QRgb blue = qRgb(0x1f, 0x77, 0xb4), orange = qRgb(0xff, 0x7f, 0x0e), green = qRgb(0x2c, 0xa0, 0x2c);
        for (const QString& f : expected) {
            const QString path = out.filePath(f);
            if (f.endsWith(".png")) {
                ++pngs;
                QImage img(path);
                QVERIFY2(!img.isNull(), qPrintable(f));
                QCOMPARE(img.size(), QSize(640, 300));
                QSet<QRgb> colours;
                for (int y = 0; y < img.height(); y += 2)
                    for (int x = 0; x < img.width(); x += 2) colours.insert(img.pixel(x, y));
                QVERIFY2(colours.size() > 20, qPrintable(f));
                // The series the figure names, in the lab's colours (HRSMC blue, HRFSMC orange)
                // and the report's green for HRFSMC with k1 = 5.
                const bool hrfsmcOnly = f.contains("_hrfsmc-k1-0.01"), hrsmcOnly = f.contains("_hrsmc.");
                const bool large = f.contains("_k1-5.");
                QCOMPARE(hasColour(img, blue), !hrfsmcOnly);
                QCOMPARE(hasColour(img, orange), !hrsmcOnly && !large);
                QCOMPARE(hasColour(img, green), large);
            } else if (f.endsWith(".svg")) {
                ++svgs;
                QFile file(path);
                QVERIFY(file.open(QIODevice::ReadOnly));
                const QByteArray bytes = file.readAll();
                QVERIFY(bytes.contains("<svg"));
                QXmlStreamReader xml(bytes);
                while (!xml.atEnd()) xml.readNext();
                QVERIFY2(!xml.hasError(), qPrintable(f + ": " + xml.errorString()));
            } else if (f.endsWith(".csv")) {
                ++csvs;
                QFile file(path);
                QVERIFY(file.open(QIODevice::ReadOnly));
                std::istringstream in(file.readAll().toStdString());
                std::string error;
                const auto table = core::readCsv(in, error, {"controller"});
                QVERIFY2(table, error.c_str());
                // Rows t = 0, Ts, …, duration for both lanes (Ts = 1 ms).
                const double duration = f.contains("pendubot") ? 1.0 : 1.2;
                const auto perLane = static_cast<std::size_t>(std::llround(duration / 1e-3)) + 1;
                QCOMPARE(table->rows.size(), 2 * perLane);
            }
        }
        QCOMPARE(pngs, 32);
        QCOMPARE(svgs, 32);
        QCOMPARE(csvs, 8);

        const QString md = readText(out.filePath("report.md"));
        const QStringList ids{"P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "P9", "G1", "G2", "G3",
                              "G4", "G5", "G6", "D1", "D2", "D3", "D4", "D5", "D6", "D7", "D8", "C1"};
        for (const char* setting : {"default", "paper-like"})
            for (const QString& id : ids) QCOMPARE(md.count(QString("- Verdict %1 (%2): ").arg(id, setting)), 1);
        QCOMPARE(md.count("- Verdict "), 48);
        // claims.json: one object per claim and setting, each verdict as the report gives it.
        QCOMPARE(r.claimsPath, out.filePath("claims.json"));
        QFile claimsFile(r.claimsPath);
        QVERIFY(claimsFile.open(QIODevice::ReadOnly));
        const QJsonArray claims = QJsonDocument::fromJson(claimsFile.readAll()).array();
        QCOMPARE(claims.size(), 48);
        QCOMPARE(r.claims.claims.size(), std::size_t{48});
        for (const auto& item : claims) {
            const QJsonObject c = item.toObject();
            const auto* j = r.claims.find(c["id"].toString(), c["setting"].toString());
            QVERIFY(j);
            QCOMPARE(c["verdict"].toString(), QString(report::outcomeKey(j->verdict.outcome)));
            QCOMPARE(c["measured"].toArray().size(), 5);  // seeds 1–5
            QCOMPARE(c["grid"].toArray().size(), 12);
        }
        QVERIFY(md.contains("hsmc-cli reproduce"));
        QVERIFY(md.contains("seed 1"));
        QVERIFY(!md.contains("SPEC"));
        for (const QString& f : expected)
            if (f.endsWith(".png")) QVERIFY2(md.contains("](" + f + ")"), qPrintable(f + " is not in the report"));
        QCOMPARE(r.settings.size(), std::size_t{2});

        // The two formats say the same: each verdict, read back by Qt's own parsers.
        const QString html = readText(out.filePath("report.html"));
        QVERIFY(!html.contains("SPEC"));
        QTextDocument fromMd, fromHtml;
        fromMd.setMarkdown(md);
        fromHtml.setHtml(html);
        for (const auto& j : r.claims.claims) {
            const QString line =
                QString("Verdict %1 (%2): %3").arg(j.spec().id, j.setting, report::outcomeText(j.verdict.outcome));
            QVERIFY2(fromMd.toPlainText().contains(line), qPrintable(line));
            QVERIFY2(fromHtml.toPlainText().contains(line), qPrintable(line));
        }
    }

    // The shape a seed sweep and a settings grid use: more settings, metrics only.
    void metricsOnlySettingsAddVerdictsNotFiles()
    {
        QTemporaryDir tmp;
        auto o = quick(tmp.filePath("out"), 0.2);
        report::ReproductionSetting seed2 = o.settings[0];  // default, seed 2
        seed2.id = "default-seed-2";
        seed2.seed = 2;
        seed2.outputs = false;
        report::ReproductionSetting grid = o.settings[0];  // the default presets turned paper-like
        grid.id = "none-0.001";
        grid.mismatch = core::MismatchTerm::None;
        grid.sScale = 0.001;
        grid.outputs = false;
        const QStringList standardFiles = report::expectedFiles(o);
        o.settings.push_back(seed2);
        o.settings.push_back(grid);
        QCOMPARE(report::expectedFiles(o), standardFiles);

        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        QVERIFY(runner.start(o));
        QVERIFY(finished.wait(kWaitMs));
        const ReproductionResult r = resultOf(finished);
        QVERIFY2(r.succeeded(), qPrintable(r.message));
        QCOMPARE(r.files, standardFiles);
        QVERIFY(!QFileInfo::exists(QDir(o.outDir).filePath(seed2.id)));
        QCOMPARE(r.settings.size(), std::size_t{4});
        QCOMPARE(r.settings[2].id, seed2.id);
        QCOMPARE(r.settings[3].id, grid.id);
        // The paper-like presets differ from the default ones only in the mismatch term and
        // S_scale, so the grid point (none, 0.001) on the default presets is the paper-like run.
        const auto& like = r.settings[1].metrics;
        const auto& gridded = r.settings[3].metrics;
        QCOMPARE(gridded.pendubot.hrfsmcK1Small.rmsULastSecond, like.pendubot.hrfsmcK1Small.rmsULastSecond);
        QCOMPARE(gridded.pendubot.hrfsmcK1Large.settlingTime[0], like.pendubot.hrfsmcK1Large.settlingTime[0]);
        QCOMPARE(gridded.cartDoublePendulum.hrsmc.peakAbsU, like.cartDoublePendulum.hrsmc.peakAbsU);
        // Another seed, another disturbance sequence: other numbers.
        QVERIFY(r.settings[2].metrics.pendubot.hrsmc.rmsULastSecond !=
                r.settings[0].metrics.pendubot.hrsmc.rmsULastSecond);
        const QString md = readText(r.reportPath);
        QCOMPARE(md.count("- Verdict C1 ("), 4);
        QVERIFY(md.contains("- Verdict P3 (default-seed-2): "));
        QVERIFY(md.contains("with the seed of each setting"));
        // A setting with a seed of its own is judged on that seed alone; the others on seeds 1–5.
        const auto* own = r.claims.find("P3", seed2.id);
        QVERIFY(own);
        QCOMPARE(own->verdict.seeds, std::vector<std::uint64_t>{2});
        QCOMPARE(r.claims.find("P3", "default")->verdict.seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
    }

    void oneFigurePerEventLoopTurn()
    {
        QTemporaryDir tmp;
        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        // A zero-interval timer fires once per turn of the event loop: if the figures shared a
        // turn, no tick would fall between two of them.
        QTimer ticker;
        ticker.setInterval(0);
        int ticks = 0, figures = 0, ticksAtLastFigure = -1, figuresWithoutTick = 0;
        connect(&ticker, &QTimer::timeout, this, [&] { ++ticks; });
        connect(&runner, &ReproductionRunner::progress, this, [&](int, int, const QString& what) {
            if (!what.startsWith("drew ")) return;
            if (figures > 0 && ticks == ticksAtLastFigure) ++figuresWithoutTick;
            ++figures;
            ticksAtLastFigure = ticks;
        });
        ticker.start();
        QVERIFY(runner.start(quick(tmp.filePath("out"))));
        QVERIFY(finished.wait(kWaitMs));
        QVERIFY2(resultOf(finished).succeeded(), qPrintable(resultOf(finished).message));
        QCOMPARE(figures, 32);
        QCOMPARE(figuresWithoutTick, 0);
    }

    void cancelGivesCancelledAndNoReport_data()
    {
        QTest::addColumn<QString>("when");
        QTest::newRow("while simulating") << "simulated";
        QTest::newRow("while drawing") << "drew";
    }
    void cancelGivesCancelledAndNoReport()
    {
        QFETCH(QString, when);
        QTemporaryDir tmp;
        // While simulating: full-length runs one after another, so that the cancel (on the first
        // finished case) lands while the others run.
        auto o = quick(tmp.filePath("out"), when == "drew" ? 0.05 : 1.0);
        if (when != "drew") o.threads = 1;
        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        int drawn = 0;
        bool cancelled = false;
        connect(&runner, &ReproductionRunner::progress, this, [&](int, int, const QString& what) {
            if (what.startsWith("drew ")) ++drawn;
            if (!cancelled && what.startsWith(when)) {
                cancelled = true;
                runner.cancel();
            }
        });
        QVERIFY(runner.start(o));
        QVERIFY(finished.wait(kWaitMs));
        QCOMPARE(finished.count(), 1);
        const ReproductionResult r = resultOf(finished);
        QVERIFY(cancelled);
        QVERIFY2(r.status == ReproductionResult::Status::Cancelled, qPrintable(r.message));
        QVERIFY2(r.message.contains("cancelled"), qPrintable(r.message));
        QVERIFY(r.reportPath.isEmpty());
        QVERIFY(!QFile::exists(QDir(o.outDir).filePath("report.md")));
        QVERIFY(!QFile::exists(QDir(o.outDir).filePath("report.html")));
        QVERIFY(r.settings.empty());
        if (when == "drew") {
            QCOMPARE(drawn, 1);               // cancel stops within one figure
            QCOMPARE(r.files.size(), 8 + 1);  // the traces and one figure
        } else {
            QCOMPARE(drawn, 0);
            for (const QString& f : r.files) QVERIFY2(f.endsWith(".csv"), qPrintable(f));
        }
        for (const QString& f : r.files) QVERIFY2(QFile::exists(QDir(o.outDir).filePath(f)), qPrintable(f));
        QVERIFY(!runner.isRunning());
        // The runner can run again afterwards, and that run is not cancelled.
        cancelled = true;  // no cancel this time
        QVERIFY(runner.start(quick(tmp.filePath("again"))));
        QVERIFY(finished.wait(kWaitMs));
        QCOMPARE(finished.count(), 2);
        const auto again = finished.last().first().value<ReproductionResult>();
        QVERIFY2(again.succeeded(), qPrintable(again.message));
    }

    void unwritableFolderFailsNamingIt()
    {
        QTemporaryDir tmp;
        QFile blocker(tmp.filePath("a-file"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        QSignalSpy progress(&runner, &ReproductionRunner::progress);
        // A parent is a file: the folder cannot be created, even as root.
        QVERIFY(runner.start(quick(tmp.filePath("a-file/out"))));
        QCOMPARE(finished.count(), 0);  // never from inside start()
        QVERIFY(finished.wait(kWaitMs));
        const ReproductionResult r = resultOf(finished);
        QVERIFY(r.status == ReproductionResult::Status::Failed);
        QVERIFY(r.failure == ReproductionResult::Failure::Io);
        QVERIFY2(r.message.contains(QDir::toNativeSeparators(tmp.filePath("a-file/out"))), qPrintable(r.message));
        QVERIFY(r.files.isEmpty());
        QCOMPARE(progress.count(), 0);
    }

    void badOptionsFail()
    {
        QTemporaryDir tmp;
        auto o = quick(tmp.filePath("out"));
        o.durationScale = 0.0;
        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        QVERIFY(runner.start(o));
        QVERIFY(finished.wait(kWaitMs));
        const ReproductionResult r = resultOf(finished);
        QVERIFY(r.status == ReproductionResult::Status::Failed);
        QVERIFY(r.failure == ReproductionResult::Failure::BadOptions);
        QVERIFY2(r.message.contains("--duration-scale"), qPrintable(r.message));
        QVERIFY(!QFileInfo::exists(o.outDir));  // nothing made
    }

    void secondStartWhileRunningIsRefused()
    {
        QTemporaryDir tmp;
        ReproductionRunner runner;
        QSignalSpy finished(&runner, &ReproductionRunner::finished);
        QVERIFY(runner.start(quick(tmp.filePath("one"))));
        QVERIFY(!runner.start(quick(tmp.filePath("two"))));
        QVERIFY(finished.wait(kWaitMs));
        QTest::qWait(50);  // nothing more arrives
        QCOMPARE(finished.count(), 1);
        QVERIFY(resultOf(finished).succeeded());
        QVERIFY(!QFileInfo::exists(tmp.filePath("two")));
    }

    void destroyedWhileSimulatingStopsCleanly()
    {
        QTemporaryDir tmp;
        QPointer<ReproductionRunner> runner = new ReproductionRunner;
        QSignalSpy finished(runner.data(), &ReproductionRunner::finished);
        connect(runner.data(), &ReproductionRunner::progress, this, [&](int, int, const QString&) {
            if (runner) runner->deleteLater();  // with simulations still running on the workers
        });
        QVERIFY(runner->start(quick(tmp.filePath("out"), 1.0)));
        QTRY_VERIFY_WITH_TIMEOUT(runner.isNull(), kWaitMs);
        QTest::qWait(50);
        QCOMPARE(finished.count(), 0);
        QVERIFY(!QFile::exists(tmp.filePath("out/report.md")));
    }
};

QTEST_MAIN(TestReproductionRunner)
#include "tst_reproductionrunner.moc"
