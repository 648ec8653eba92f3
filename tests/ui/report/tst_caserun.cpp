// SPDX-License-Identifier: MIT
// runCases: every row of every lane, the same trace as the simulator's own run loop, results
// independent of the thread count, and a cancel that stops the remaining cases.
#include "CaseRun.h"

#include <QtTest>
#include "Near.h"

#include <atomic>
#include <cmath>

using namespace hsmc;
using report::CaseRun;

namespace {

core::Scenario pendubot(double duration, std::uint64_t seed)
{
    core::Scenario s = core::Scenario::paper("pendubot");
    s.duration = duration;
    s.sim.seed = seed;
    return s;
}

std::vector<CaseRun> cases(int count, double duration)
{
    std::vector<CaseRun> runs(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) runs[static_cast<std::size_t>(i)].scenario = pendubot(duration, 1 + i);
    return runs;
}

bool sameSamples(const std::vector<core::Sample>& a, const std::vector<core::Sample>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].t != b[k].t || a[k].x != b[k].x || a[k].control.u != b[k].control.u || a[k].d != b[k].d) return false;
    return true;
}

}  // namespace

class TestCaseRun : public QObject {
    Q_OBJECT

private slots:
    void keepsEveryRowOfEveryLane()
    {
        CaseRun run;
        run.scenario = pendubot(0.5, 1);
        report::runCase(run);
        QVERIFY(run.finished);
        QVERIFY2(run.stopped.empty(), run.stopped.c_str());
        QCOMPARE(run.lanes.size(), std::size_t{2});
        QCOMPARE(run.metrics.size(), std::size_t{2});
        // Rows t = 0, Ts, …, 0.5 s with Ts = 1 ms: 501 per lane.
        for (const auto& lane : run.lanes) {
            QCOMPARE(lane.size(), std::size_t{501});
            QCOMPARE(lane.front().t, 0.0);
            HSMC_COMPARE_NEAR(lane.back().t, 0.5, 1e-12);
        }
        // Both lanes start from the paper's x0 (Help ▸ Method: 0.1, 0.1, −0.1, −0.2).
        for (const auto& lane : run.lanes) {
            QCOMPARE(lane.front().x[0], 0.1);
            QCOMPARE(lane.front().x[3], -0.2);
        }
        QCOMPARE(run.metrics[0].duration, 0.5);
    }

    void sameTraceAsTheSimulatorsRunLoop()
    {
        CaseRun run;
        run.scenario = pendubot(0.8, 3);
        report::runCase(run);
        core::Simulator sim = core::makeSimulator(run.scenario);
        std::vector<core::Sample> a, b;
        sim.run(run.scenario.duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
            a.push_back(rows[0]);
            b.push_back(rows[1]);
        });
        QVERIFY(sameSamples(run.lanes[0], a));
        QVERIFY(sameSamples(run.lanes[1], b));
    }

    void metricsOnlyKeepsNoSamples()
    {
        CaseRun traced, measured;
        traced.scenario = measured.scenario = pendubot(0.6, 2);
        measured.keepTrace = false;
        report::runCase(traced);
        report::runCase(measured);
        QVERIFY(measured.finished);
        QVERIFY(measured.lanes.empty());
        QCOMPARE(measured.metrics.size(), std::size_t{2});
        for (std::size_t l = 0; l < 2; ++l) {
            QCOMPARE(measured.metrics[l].rmsULastSecond, traced.metrics[l].rmsULastSecond);
            QCOMPARE(measured.metrics[l].settlingTime[0], traced.metrics[l].settlingTime[0]);
            QCOMPARE(measured.metrics[l].signChangesLastSecond, traced.metrics[l].signChangesLastSecond);
        }
    }

    void resultsDoNotDependOnTheThreadCount()
    {
        auto serial = cases(6, 0.4);
        auto parallel = cases(6, 0.4);
        report::CaseRunOptions one;
        one.threads = 1;
        QVERIFY(report::runCases(serial, one));
        std::vector<std::size_t> order;
        QVERIFY(report::runCases(parallel,
                                 {.threads = 4, .progress = [&](std::size_t done, std::size_t total, std::size_t i) {
                                      QCOMPARE(total, std::size_t{6});
                                      QCOMPARE(done, order.size() + 1);
                                      order.push_back(i);
                                  }}));
        QCOMPARE(order.size(), std::size_t{6});
        for (std::size_t i = 0; i < serial.size(); ++i) {
            QVERIFY(serial[i].finished && parallel[i].finished);
            for (std::size_t l = 0; l < 2; ++l) QVERIFY(sameSamples(serial[i].lanes[l], parallel[i].lanes[l]));
            QCOMPARE(serial[i].metrics[1].rmsULastSecond, parallel[i].metrics[1].rmsULastSecond);
        }
        // Different seeds, different disturbances: the cases are not one run copied.
        QVERIFY(!sameSamples(serial[0].lanes[0], serial[1].lanes[0]));
    }

    void cancelStopsTheRemainingCases()
    {
        auto runs = cases(5, 0.3);
        std::atomic<bool> cancel{false};
        const bool all =
            report::runCases(runs, {.threads = 1,
                                    .progress = [&](std::size_t, std::size_t, std::size_t) { cancel = true; },
                                    .cancel = &cancel});
        QVERIFY(!all);
        QVERIFY(runs[0].finished);
        for (std::size_t i = 1; i < runs.size(); ++i) QVERIFY(!runs[i].finished);
    }

    void cancelStopsARunningCase()
    {
        CaseRun run;
        run.scenario = pendubot(1000.0, 1);  // a million samples: cancelled long before its end
        std::atomic<bool> cancel{true};
        report::runCase(run, &cancel);
        QVERIFY(!run.finished);
        QVERIFY(run.lanes.empty() || run.lanes[0].size() < 1000);
    }

    void aRefusedScenarioSaysWhy()
    {
        CaseRun run;
        run.scenario = pendubot(0.5, 1);
        run.scenario.sim.ts = -1.0;
        report::runCase(run);
        QVERIFY(run.finished);
        QVERIFY2(!run.stopped.empty(), "a negative Ts must be refused");
        QVERIFY2(run.stopped.find("ts") != std::string::npos || run.stopped.find("Ts") != std::string::npos,
                 run.stopped.c_str());
    }
};

QTEST_APPLESS_MAIN(TestCaseRun)
#include "tst_caserun.moc"
