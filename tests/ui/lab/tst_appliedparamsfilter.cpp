// SPDX-License-Identifier: MIT
// AppliedParamsFilter: a report equal to what was sent is shown at once; a late one (edits sent
// since are still on their way) is never shown when a matching report follows; one that stays
// different (the simulation holds something else) is shown after the grace period.
#include "AppliedParamsFilter.h"

#include "sim/Scenario.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

using namespace hsmc;
using hsmc::ui::AppliedParamsFilter;
using hsmc::ui::SimulationBridge;

namespace {
constexpr int kGraceMs = 150;
}

class TestAppliedParamsFilter : public QObject {
    Q_OBJECT
private slots:
    void whatWasSentIsShownAtOnce()
    {
        SimulationBridge bridge;  // never loaded: no report of its own, scenario() is what was "sent"
        AppliedParamsFilter filter(&bridge, nullptr, kGraceMs);
        QSignalSpy shown(&filter, &AppliedParamsFilter::show);
        filter.report(1, bridge.scenario().lanes[1].params);
        QCOMPARE(shown.count(), 1);
        QCOMPARE(shown.first().at(0).toInt(), 1);
    }

    void aLateReportIsSupersededByTheMatchingOne()
    {
        SimulationBridge bridge;
        AppliedParamsFilter filter(&bridge, nullptr, kGraceMs);
        QSignalSpy shown(&filter, &AppliedParamsFilter::show);
        core::ControllerParams late = bridge.scenario().lanes[0].params;
        late.k += 1.0;  // the value before the last edit
        filter.report(0, late);
        QCOMPARE(shown.count(), 0);
        filter.report(0, bridge.scenario().lanes[0].params);  // the last edit applied
        QCOMPARE(shown.count(), 1);
        QTest::qWait(2 * kGraceMs);
        QCOMPARE(shown.count(), 1);  // the late one never shows
        QCOMPARE(shown.first().at(1).value<core::ControllerParams>().k, bridge.scenario().lanes[0].params.k);
    }

    void whatTheSimulationHoldsInsteadIsShownAfterTheGrace()
    {
        SimulationBridge bridge;
        AppliedParamsFilter filter(&bridge, nullptr, kGraceMs);
        QSignalSpy shown(&filter, &AppliedParamsFilter::show);
        core::ControllerParams held = bridge.scenario().lanes[0].params;
        held.eta = 0.5;
        QElapsedTimer clock;
        clock.start();
        filter.report(0, held);
        QCOMPARE(shown.count(), 0);
        QTRY_COMPARE_WITH_TIMEOUT(shown.count(), 1, 5000);
        QVERIFY(clock.elapsed() >= kGraceMs - 5);  // not before the grace (timer granularity aside)
        QCOMPARE(shown.first().at(1).value<core::ControllerParams>().eta, 0.5);
        // The other lane is independent.
        filter.report(1, bridge.scenario().lanes[1].params);
        QCOMPARE(shown.count(), 2);
    }

    void sameComparesEveryField()
    {
        const core::ControllerParams a = core::Scenario::paper("pendubot").lanes[1].params;
        QVERIFY(AppliedParamsFilter::same(a, a));
        core::ControllerParams b = a;
        b.fuzzy.centres[6] += 1e-12;
        QVERIFY(!AppliedParamsFilter::same(a, b));
        b = a;
        b.mismatch = core::MismatchTerm::None;
        QVERIFY(!AppliedParamsFilter::same(a, b));
        b = a;
        b.dbar[1] = 0.3;
        QVERIFY(!AppliedParamsFilter::same(a, b));
    }
};

QTEST_GUILESS_MAIN(TestAppliedParamsFilter)
#include "tst_appliedparamsfilter.moc"
