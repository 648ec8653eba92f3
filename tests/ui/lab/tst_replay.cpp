// SPDX-License-Identifier: MIT
// The replay bar on the real lab window (offscreen): scrubbing to t pauses the run and shows, in
// both animations and on the cursor line, the sample the exported CSV has at t; "continue from
// here" simulates the run again from t = 0 with the recorded edits up to t, and the run that then
// goes on is the one core's batch run of the preset with those events is — bit for bit — while
// the edits recorded after t are gone from it.
#include "CsvFile.h"
#include "DataCursor.h"
#include "LabWindow.h"
#include "PlotPanel.h"
#include "ReplayBar.h"

#include "batch/RunAndMeasure.h"
#include "io/Csv.h"
#include "io/Preset.h"
#include "sim/EventEdits.h"
#include "widgets/PlantView.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cstring>
#include <fstream>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {

bool sameState(const core::State& a, const core::State& b)
{
    return std::memcmp(a.data(), b.data(), sizeof a) == 0;
}

}  // namespace

class TestReplay : public QObject {
    Q_OBJECT

    static void show(LabWindow& w)
    {
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
    }
    // Runs as fast as possible to about t (the run pauses wherever the thread is then).
    static void runTo(LabWindow& w, double t)
    {
        w.setRate(0.0);
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().lastTime() >= t, 30000);
        w.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!w.bridge()->status().running, 10000);
        QTest::qWait(100);  // the last frames drained
    }

private slots:
    void scrubbingShowsTheRecordedSample()
    {
        const core::Scenario s = core::Scenario::paper("pendubot");
        LabWindow w(s);
        show(w);
        runTo(w, 2.0);
        ui::ReplayBar* bar = w.replayBar();
        QVERIFY(bar->scrubTo(1.2345));
        QVERIFY(std::abs(bar->scrubbedTime() - 1.2345) <= 0.5e-3 + 1e-12);  // the nearest sample at Ts = 1 ms
        QCOMPARE(*w.dataCursor()->time(), bar->scrubbedTime());

        // The same sample in the CSV the lab exports, and in core's own run of the scenario.
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("run.csv"));
        QVERIFY(w.exportRunCsv(csv));
        core::Scenario shorter = s;
        shorter.duration = 1.3;
        core::State x[2];
        const auto k = static_cast<std::uint64_t>(std::llround(bar->scrubbedTime() / 1e-3));
        core::RunOptions options;
        options.sink = [&](std::uint64_t i, std::span<const core::Sample> lanes) {
            if (i == k)
                for (int lane = 0; lane < 2; ++lane) x[lane] = lanes[static_cast<std::size_t>(lane)].x;
        };
        QVERIFY(core::runAndMeasure(shorter, options).finished());
        const auto views = w.findChildren<ui::PlantView*>();
        QCOMPARE(views.size(), 2);
        for (ui::PlantView* v : views) {
            const int lane = v->objectName() == QStringLiteral("viewHrsmc") ? 0 : 1;
            QVERIFY2(sameState(v->state(), x[lane]), qPrintable(v->objectName()));
            QCOMPARE(v->time(), bar->scrubbedTime());
        }
        // The CSV's HRSMC row at that time has the same x1, bit for bit (17 digits).
        std::string why;
        const auto table = test::readCsvFile(csv, why, {"controller"});
        QVERIFY2(table, why.c_str());
        const int tCol = test::numericColumn(*table, "t"), x1Col = test::numericColumn(*table, "x1");
        QVERIFY(tCol >= 0 && x1Col >= 0);
        bool found = false;
        for (std::size_t r = 0; r < table->rows.size(); ++r) {
            if (table->text[r].at(0) != "HRSMC") continue;
            const auto& row = table->rows[r];
            if (std::abs(row[static_cast<std::size_t>(tCol)] - bar->scrubbedTime()) > 1e-9) continue;
            QCOMPARE(row[static_cast<std::size_t>(x1Col)], x[0][0]);
            found = true;
        }
        QVERIFY(found);
    }

    void continueFromHereIsTheRunUpToThere()
    {
        const core::Scenario s = core::Scenario::paper("pendubot");
        LabWindow w(s);
        show(w);
        w.setRate(0.0);
        w.run();
        // An edit early in the run and one late: continuing from between them keeps the first.
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().lastTime() >= 0.5, 30000);
        QVERIFY(w.bridge()->setParameter(ui::Target::Both, "k", 3.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().events().size() == 1 && w.recorder().lastTime() >= 3.0, 30000);
        QVERIFY(w.bridge()->setParameter(ui::Target::Hrsmc, "eta", 2.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().events().size() == 2 && w.recorder().lastTime() >= 4.0, 30000);
        w.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!w.bridge()->status().running, 10000);
        const core::EventLog log = w.recorder().events();
        const std::uint64_t lateSample = log.events()[1].sample;
        const double tLate = static_cast<double>(lateSample) * 1e-3;
        QVERIFY(tLate > 2.5);

        ui::ReplayBar* bar = w.replayBar();
        QVERIFY(bar->scrubTo(tLate - 0.5));
        const double from = bar->scrubbedTime();
        QSignalSpy continued(bar, &ui::ReplayBar::continued);
        QVERIFY(bar->continueFromHere(false));
        QTRY_VERIFY_WITH_TIMEOUT(continued.count() == 1, 30000);
        QCOMPARE(continued.at(0).at(0).toDouble(), from);
        QTest::qWait(100);

        // What the lab holds now: k = 3 on both (the early edit), eta as the paper has it.
        QCOMPARE(w.bridge()->scenario().lanes[0].params.k, 3.0);
        QCOMPARE(w.bridge()->scenario().lanes[0].params.eta, s.lanes[0].params.eta);
        QCOMPARE(w.recorder().events().size(), std::size_t{1});
        QCOMPARE(w.recorder().lastTime(), from);

        // Run on past where the late edit was: core's batch run of the scenario with the early
        // edit only (the late one, eta on HRSMC, would change x from its sample + 1 on).
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().lastTime() >= from + 1.0, 30000);
        w.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!w.bridge()->status().running, 10000);
        QTest::qWait(100);
        const core::EventLog early = log.before(lateSample);
        core::Scenario batch = s;
        batch.duration = from + 1.0;
        std::vector<core::Sample> hrsmc;
        core::RunOptions options;
        options.events = &early;
        options.sink = [&](std::uint64_t, std::span<const core::Sample> lanes) { hrsmc.push_back(lanes[0]); };
        QVERIFY(core::runAndMeasure(batch, options).finished());
        ui::SamplePair p;
        for (double t : {0.25, from - 0.1, from + 0.001, from + 0.25, from + 0.75, from + 1.0}) {
            QVERIFY(w.recorder().lastTime() >= t);
            QVERIFY(bar->scrubTo(t));
            const auto k = static_cast<std::size_t>(std::llround(bar->scrubbedTime() / 1e-3));
            QVERIFY(k < hrsmc.size());
            QVERIFY(w.replayBar() && w.findChild<ui::PlantView*>(QStringLiteral("viewHrsmc")));
            QVERIFY2(sameState(w.findChild<ui::PlantView*>(QStringLiteral("viewHrsmc"))->state(), hrsmc[k].x),
                     qPrintable(QString::number(t)));
        }
    }

    void aRunSavedAsPresetReplaysItAndKeepsItsEvents()
    {
        // Edit and kick during a run, save the run as a preset: the file holds the values the run
        // started from and both events, and core's batch run of it is the lab's run, bit for bit.
        // Opened again in the lab and saved under another name, the events stay in the file.
        const core::Scenario s = core::Scenario::paper("pendubot");
        LabWindow w(s);
        show(w);
        w.setRate(0.0);
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().lastTime() >= 0.3, 30000);
        QVERIFY(w.bridge()->setParameter(ui::Target::Both, "k", 4.5));
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().events().size() == 1, 30000);
        QString why;
        QVERIFY2(w.bridge()->kick(1, 0.1, 0.05, &why), qPrintable(why));
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().events().size() == 2, 30000);
        const std::uint64_t kickAt = w.recorder().events().events()[1].sample;
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().lastTime() >= static_cast<double>(kickAt) * 1e-3 + 1.0, 30000);
        w.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!w.bridge()->status().running, 10000);
        QTest::qWait(100);

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("run.json"));
        QVERIFY(w.saveRunAsPreset(path));
        const io::PresetResult r = io::loadPreset(path);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.events.size(), std::size_t{2});
        QCOMPARE(r.events.events()[1].kind, core::EventKind::Kick);
        QCOMPARE(r.scenario->lanes[0].params.k, s.lanes[0].params.k);  // the starting value, not 4.5

        core::Scenario batch = *r.scenario;
        batch.duration = w.recorder().lastTime();
        std::vector<std::array<core::Sample, 2>> rows;
        core::RunOptions options;
        options.events = &r.events;
        options.sink = [&](std::uint64_t, std::span<const core::Sample> lanes) {
            rows.push_back({lanes[0], lanes[1]});
        };
        QVERIFY(core::runAndMeasure(batch, options).finished());
        ui::ReplayBar* bar = w.replayBar();
        for (const std::uint64_t k : {std::uint64_t{100}, kickAt, kickAt + 1, kickAt + 60, kickAt + 900}) {
            QVERIFY(k < rows.size());
            QVERIFY(bar->scrubTo(static_cast<double>(k) * 1e-3));
            for (int lane = 0; lane < 2; ++lane)
                QVERIFY2(sameState(w.findChild<ui::PlantView*>(lane == 0 ? QStringLiteral("viewHrsmc")
                                                                         : QStringLiteral("viewHrfsmc"))
                                       ->state(),
                                   rows[k][static_cast<std::size_t>(lane)].x),
                         qPrintable(QStringLiteral("sample %1 lane %2").arg(k).arg(lane)));
        }

        QVERIFY(w.openPresetFile(path));
        const QString again = dir.filePath(QStringLiteral("again.json"));
        QVERIFY(w.savePresetAs(again));
        const io::PresetResult r2 = io::loadPreset(again);
        QVERIFY2(r2.ok(), qPrintable(r2.error));
        QCOMPARE(r2.events.events(), r.events.events());
    }

    void aScrubHoldsUntilTheRunGoesOn()
    {
        // Scrubbing a running lab pauses it; the pose shown stays the scrubbed one while the last
        // samples drain and the reports come in, until Run makes the slider follow the run again.
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.setRate(1.0);
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().lastTime() >= 1.0, 30000);
        ui::ReplayBar* bar = w.replayBar();
        QVERIFY(bar->scrubTo(0.5));
        auto* view = w.findChild<ui::PlantView*>(QStringLiteral("viewHrsmc"));
        const core::State x = view->state();
        QTest::qWait(400);  // frames, status reports, the pause taking effect
        QVERIFY(!w.bridge()->status().running);
        QVERIFY(bar->scrubbed());
        QVERIFY(sameState(view->state(), x));
        QCOMPARE(view->time(), bar->scrubbedTime());
        w.run();
        QVERIFY(!bar->scrubbed());
        QTRY_VERIFY_WITH_TIMEOUT(view->time() > w.recorder().lastTime() - 0.2 && view->time() > 1.0, 10000);
        w.pause();
    }

    void nothingRecordedNothingToScrub()
    {
        LabWindow w(core::Scenario::paper("cart-double-pendulum"));
        show(w);
        QVERIFY(!w.replayBar()->continueFromHere());
        QVERIFY(!w.replayBar()->continueAction()->isEnabled());
    }
};

QTEST_MAIN(TestReplay)
#include "tst_replay.moc"
