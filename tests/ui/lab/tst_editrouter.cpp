// SPDX-License-Identifier: MIT
// EditRouter with a real bridge and no window: an edit the bridge takes is reported accepted and
// reaches the simulation; one it refuses is reported with the bridge's reason (naming the field)
// and nothing is sent; a new sample period is announced for the plots.
#include "EditRouter.h"

#include "sim/Scenario.h"

#include <QSignalSpy>
#include <QtTest>

using namespace hsmc;
using hsmc::ui::EditRouter;
using hsmc::ui::SimulationBridge;
using hsmc::ui::Target;

class TestEditRouter : public QObject {
    Q_OBJECT
private slots:
    void anAcceptedEditReachesTheSimulation()
    {
        SimulationBridge bridge;
        QVERIFY(bridge.load(core::Scenario::paper("pendubot")));
        EditRouter router(&bridge);
        QSignalSpy accepted(&router, &EditRouter::accepted);
        QSignalSpy refused(&router, &EditRouter::refused);
        router.editParameter(Target::Hrsmc, QStringLiteral("k"), 4.25);
        QCOMPARE(accepted.count(), 1);
        QCOMPARE(refused.count(), 0);
        QCOMPARE(bridge.scenario().lanes[0].params.k, 4.25);
        QTRY_COMPARE_WITH_TIMEOUT(bridge.appliedParams(0).k, 4.25, 5000);
        // The other lane was not the target.
        QCOMPARE(bridge.appliedParams(1).k, core::Scenario::paper("pendubot").lanes[1].params.k);
    }

    void aRefusedEditSaysWhyAndSendsNothing_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("value");
        QTest::newRow("lambda1 = 0") << "lambda1" << 0.0;  // a layer weight must be non-zero
        QTest::newRow("c1 < 0") << "c1" << -1.0;           // slopes are positive
        QTest::newRow("unknown") << "gain9" << 1.0;
    }
    void aRefusedEditSaysWhyAndSendsNothing()
    {
        QFETCH(QString, name);
        QFETCH(double, value);
        SimulationBridge bridge;
        const core::Scenario paper = core::Scenario::paper("pendubot");
        QVERIFY(bridge.load(paper));
        EditRouter router(&bridge);
        QSignalSpy accepted(&router, &EditRouter::accepted);
        QSignalSpy refused(&router, &EditRouter::refused);
        QSignalSpy applied(&bridge, &SimulationBridge::paramsApplied);
        QTRY_VERIFY(applied.count() >= 2);  // the load's report, one per lane
        applied.clear();
        router.editParameter(Target::Both, name, value);
        QCOMPARE(accepted.count(), 0);
        QCOMPARE(refused.count(), 1);
        QVERIFY2(refused.first().first().toString().contains(name), qPrintable(refused.first().first().toString()));
        QCOMPARE(bridge.scenario().lanes[0].params.lambda[0], paper.lanes[0].params.lambda[0]);
        QCOMPARE(bridge.scenario().lanes[0].params.c[0], paper.lanes[0].params.c[0]);
        // Nothing reached the worker: no report of applied parameters follows.
        QTest::qWait(200);
        QCOMPARE(applied.count(), 0);
    }

    void aNewSamplePeriodIsAnnounced()
    {
        SimulationBridge bridge;
        QVERIFY(bridge.load(core::Scenario::paper("pendubot")));
        EditRouter router(&bridge);
        QSignalSpy period(&router, &EditRouter::samplePeriodChanged);
        core::SimulationConfig c = bridge.scenario().sim;
        c.amplitude = 0.05;  // not the period
        router.editSimulation(c);
        QCOMPARE(period.count(), 0);
        c.ts = 2e-3;
        router.editSimulation(c);
        QCOMPARE(period.count(), 1);
        QCOMPARE(period.first().first().toDouble(), 2e-3);
        QCOMPARE(bridge.scenario().sim.ts, 2e-3);
        QCOMPARE(bridge.scenario().sim.amplitude, 0.05);
    }

    void theFuzzyBlockGoesToItsLaneOnly()
    {
        SimulationBridge bridge;
        const core::Scenario paper = core::Scenario::paper("pendubot");
        QVERIFY(bridge.load(paper));
        EditRouter router(&bridge);
        QSignalSpy refused(&router, &EditRouter::refused);
        core::FuzzyParams f = paper.lanes[1].params.fuzzy;
        f.centres[0] = 0.8;
        router.editFuzzy(f);
        QCOMPARE(refused.count(), 0);
        QTRY_COMPARE_WITH_TIMEOUT(bridge.appliedParams(EditRouter::kFuzzyLane).fuzzy.centres[0], 0.8, 5000);
        QCOMPARE(bridge.appliedParams(0).fuzzy.centres[0], paper.lanes[0].params.fuzzy.centres[0]);
        // Peaks out of order are refused.
        std::swap(f.peaks[2], f.peaks[3]);
        router.editFuzzy(f);
        QCOMPARE(refused.count(), 1);
    }
};

QTEST_GUILESS_MAIN(TestEditRouter)
#include "tst_editrouter.moc"
