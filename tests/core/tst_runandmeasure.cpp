// SPDX-License-Identifier: MIT
// core::runAndMeasure: the one run-and-measure loop of the CLI, the report and the batch.
#include "CoreTestTypes.h"
#include "Near.h"
#include "batch/RunAndMeasure.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <cstring>

using namespace hsmc::core;

namespace {

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameMetrics(const Metrics& a, const Metrics& b)
{
    bool ok = a.states == b.states && sameBits(a.peakAbsU, b.peakAbsU) && sameBits(a.integralU2, b.integralU2) &&
              sameBits(a.chatteringIndex, b.chatteringIndex) && sameBits(a.rmsULastSecond, b.rmsULastSecond) &&
              a.signChangesLastSecond == b.signChangesLastSecond;
    for (int j = 0; j < a.states; ++j)
        ok = ok && sameBits(a.settlingTime[j], b.settlingTime[j]) && sameBits(a.iae[j], b.iae[j]) &&
             sameBits(a.overshoot[j], b.overshoot[j]);
    return ok;
}

// The reaching gain as recovered from one sample: u_reach = −k·S_n / Σ alpha_i b_i.
double reachingGainOf(const Sample& s)
{
    return s.control.uReaching * s.control.denominator / -s.control.surfaces.Sn;
}

}  // namespace

class TestRunAndMeasure : public QObject {
    Q_OBJECT
private slots:
    void measuresWhatTheSimulatorRuns();
    void selectedLanesOnly();
    void eventsFollowTheirLanes();
    void aFallIsNotSettled();
    void aRunStillMovingIsNotSettled();
    void invalidScenarioIsRefused();
    void cancelStopsWithinTheNextPoll();
};

void TestRunAndMeasure::measuresWhatTheSimulatorRuns()
{
    const Scenario s = Scenario::paper("cart-double-pendulum");
    Simulator sim = makeSimulator(s);
    std::vector<MetricsAccumulator> acc(2, MetricsAccumulator(6, s.sim.ts));
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        acc[0].add(rows[0]);
        acc[1].add(rows[1]);
    });
    std::uint64_t sinkRows = 0, lastK = 0;
    std::size_t width = 0;
    RunOptions options;
    options.sink = [&](std::uint64_t k, std::span<const Sample> rows) {
        width = rows.size();
        lastK = k;
        ++sinkRows;
    };
    const RunResult r = runAndMeasure(s, options);
    QVERIFY2(r.finished(), r.message.c_str());
    QVERIFY(r.message.empty());
    // Rows t = 0, 1 ms, …, 6 s (the paper's duration).
    QCOMPARE(r.samples, std::uint64_t{6001});
    QCOMPARE(sinkRows, r.samples);
    QCOMPARE(width, std::size_t{2});
    QCOMPARE(lastK, std::uint64_t{6000});
    HSMC_COMPARE_NEAR(r.tEnd, 6.0, 1e-12);
    QCOMPARE(r.lanes.size(), std::size_t{2});
    QVERIFY(sameMetrics(r.lanes[0], acc[0].result()));
    QVERIFY(sameMetrics(r.lanes[1], acc[1].result()));
    // The paper's case settles well within its run (Help ▸ Method: about 3.5 s).
    QVERIFY(r.lanes[0].settlingTimeAll() < 4.5);
}

void TestRunAndMeasure::selectedLanesOnly()
{
    Scenario s = Scenario::paper("pendubot");
    s.duration = 1.0;
    const RunResult both = runAndMeasure(s);
    RunOptions options;
    options.lanes = 2;
    std::size_t width = 0;
    options.sink = [&](std::uint64_t, std::span<const Sample> rows) { width = rows.size(); };
    const RunResult one = runAndMeasure(s, options);
    QCOMPARE(width, std::size_t{1});
    QCOMPARE(one.lanes.size(), std::size_t{1});
    QVERIFY(sameMetrics(one.lanes[0], both.lanes[1]));
    options.lanes = 0;
    const RunResult none = runAndMeasure(s, options);
    QCOMPARE(none.status, RunStatus::Refused);
    QVERIFY2(QString::fromStdString(none.message).contains("no lane"), none.message.c_str());
}

void TestRunAndMeasure::eventsFollowTheirLanes()
{
    // Lane masks name the scenario's lanes, also when only some of them run.
    Scenario s = Scenario::paper("pendubot");
    s.duration = 0.1;
    EventLog log;
    Event e;
    e.sample = 20;
    e.lanes = 2;  // lane 1 (HRFSMC)
    e.changes = {{"k", "7.5"}};
    log.add(e);
    RunOptions options;
    options.lanes = 2;
    options.events = &log;
    std::vector<Sample> rows;
    options.sink = [&](std::uint64_t, std::span<const Sample> r) { rows.push_back(r[0]); };
    QVERIFY(runAndMeasure(s, options).finished());
    HSMC_COMPARE_NEAR(reachingGainOf(rows[19]), s.lanes[1].params.k, 1e-9);
    HSMC_COMPARE_NEAR(reachingGainOf(rows[20]), 7.5, 1e-9);
    // An edit of lane 0 only does nothing to a run of lane 1.
    log.clear();
    e.lanes = 1;
    log.add(e);
    std::vector<Sample> untouched;
    options.sink = [&](std::uint64_t, std::span<const Sample> r) { untouched.push_back(r[0]); };
    QVERIFY(runAndMeasure(s, options).finished());
    HSMC_COMPARE_NEAR(reachingGainOf(untouched[20]), s.lanes[1].params.k, 1e-9);
}

void TestRunAndMeasure::aFallIsNotSettled()
{
    Scenario s = Scenario::paper("pendubot");
    for (Lane& lane : s.lanes) QVERIFY(!setParameter(lane.params, "lambda1", 1.92));
    const RunResult r = runAndMeasure(s);
    QCOMPARE(r.status, RunStatus::Fell);
    QVERIFY(r.tEnd < s.duration);
    QVERIFY(r.samples > 0);
    for (const Metrics& m : r.lanes) {
        QVERIFY(std::isnan(m.settlingTimeAll()));
        for (int j = 0; j < 4; ++j) QVERIFY(std::isnan(m.settlingTime[j]));
    }
}

void TestRunAndMeasure::aRunStillMovingIsNotSettled()
{
    // After 0.3 s the Pendubot's links are still on their way (they settle in about 1.5 s):
    // the run finishes, but its settling time is "not settled", not 0.3 s.
    Scenario s = Scenario::paper("pendubot");
    s.duration = 0.3;
    const RunResult r = runAndMeasure(s);
    QVERIFY(r.finished());
    QVERIFY(std::isnan(r.lanes[0].settlingTime[0]));
    QVERIFY(std::isnan(r.lanes[0].settlingTimeAll()));
    s.duration = 5.0;
    const RunResult full = runAndMeasure(s);
    QVERIFY(full.lanes[0].settlingTimeAll() > 0.3 && full.lanes[0].settlingTimeAll() < 2.0);
}

void TestRunAndMeasure::invalidScenarioIsRefused()
{
    Scenario s = Scenario::paper("pendubot");
    s.lanes[1].params.fuzzy.centres[0] = -1.0;
    const RunResult r = runAndMeasure(s);
    QCOMPARE(r.status, RunStatus::Refused);
    QVERIFY2(QString::fromStdString(r.message).contains("y1"), r.message.c_str());
    QVERIFY(r.lanes.empty());
}

void TestRunAndMeasure::cancelStopsWithinTheNextPoll()
{
    Scenario s = Scenario::paper("pendubot");
    s.duration = 100.0;
    std::atomic<bool> cancel{false};
    RunOptions options;
    options.cancel = &cancel;
    options.sink = [&](std::uint64_t k, std::span<const Sample>) {
        if (k == 5000) cancel = true;
    };
    const RunResult r = runAndMeasure(s, options);
    QCOMPARE(r.status, RunStatus::Cancelled);
    // The token is read every 1024 samples: the 5001st row sets it, the 5120th reads it.
    QCOMPARE(r.samples, std::uint64_t{5120});
    QVERIFY(std::isnan(r.lanes[0].settlingTimeAll()));
}

QTEST_APPLESS_MAIN(TestRunAndMeasure)
#include "tst_runandmeasure.moc"
