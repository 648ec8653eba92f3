// SPDX-License-Identifier: MIT
// core::SimulationWorker without Qt: the simulation thread, its commands, ring and mailbox. What
// the Qt bridge adds (signals on a timer) is tests/ui/bridge's subject; here: edits become events
// stamped with the sample they took effect before, only the names and lanes that changed; a run
// storming with live edits, recorded that way, replays bit for bit through runAndMeasure; the
// pacer's injected clock holds the run to it. Every wait is bounded (TSan runs this: -L threads).
#include "CoreTestTypes.h"
#include "batch/RunAndMeasure.h"
#include "sim/SimulationWorker.h"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <cstring>
#include <functional>
#include <limits>
#include <thread>

using namespace hsmc::core;
using namespace std::chrono_literals;

namespace {

constexpr auto kTimeout = 60s;  // generous: TSan slows everything down ~10x

// Polls pred every millisecond until it holds or the timeout passes.
bool waitFor(const std::function<bool()>& pred, std::chrono::milliseconds timeout = kTimeout)
{
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!pred()) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(1ms);
    }
    return true;
}

// Everything the worker reported, accumulated across takeReports() calls.
struct Seen {
    std::vector<SampleFrame> frames;
    std::vector<AppliedEdit> edits;
    std::vector<std::string> stops;
    std::vector<std::pair<double, std::string>> refused;
    std::optional<ControllerParams> params[2];
    WorkerStatus status;
    std::optional<double> replayedTo;
    void take(SimulationWorker& w)
    {
        w.drain([&](const SampleFrame& f) { frames.push_back(f); });
        WorkerReports r = w.takeReports();
        if (r.status) status = *r.status;
        if (r.replayedTo) replayedTo = r.replayedTo;
        for (auto& e : r.edits) edits.push_back(std::move(e));
        for (auto& s : r.stops) stops.push_back(std::move(s));
        for (auto& x : r.refused) refused.push_back(std::move(x));
        for (int lane = 0; lane < 2; ++lane)
            if (r.params[lane]) params[lane] = r.params[lane];
    }
};

bool sameRow(const Sample& a, const Sample& b)
{
    return std::memcmp(&a.t, &b.t, sizeof a.t) == 0 && std::memcmp(a.x.data(), b.x.data(), sizeof a.x) == 0 &&
           std::memcmp(a.d.data(), b.d.data(), sizeof a.d) == 0 &&
           std::memcmp(&a.control.u, &b.control.u, sizeof a.control.u) == 0 &&
           std::memcmp(&a.control.eta, &b.control.eta, sizeof a.control.eta) == 0;
}

}  // namespace

class TestSimulationWorker : public QObject {
    Q_OBJECT
private slots:
    void editsBecomeEventsAtTheirSample();
    void onlyWhatChanged();
    void kicksAreEventsOfBothLanes();
    void liveEditsReplayBitForBit_data();
    void liveEditsReplayBitForBit();
    void fullSpeedToRealTimeDropsNothing();
    void continueFromHereIsTheSameRun();
    void aBadReplayIsRefused();
    void theInjectedClockPacesTheRun();
    void replacedRunsReportNothing();
    void tooManyLanesAreRefused();
};

void TestSimulationWorker::kicksAreEventsOfBothLanes()
{
    // A kick is stamped with the sample it acts from, reported in words, and pushes both lanes
    // from that sample: their next rows leave the un-kicked run together. A refused kick (a joint
    // the Pendubot lacks) is reported and the run goes on.
    const Scenario s = Scenario::paper("pendubot");
    Simulator reference = makeSimulator(s);
    std::vector<std::array<Sample, 2>> plain;
    reference.run(0.01, [&](std::uint64_t, std::span<const Sample> r) { plain.push_back({r[0], r[1]}); });
    SimulationWorker w;
    QVERIFY(!w.load(s));
    Seen seen;
    for (int i = 0; i < 3; ++i) w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 3; }));
    w.kick(5, 1.0, 0.05);
    w.kick(1, 0.1, 0.05);
    for (int i = 0; i < 3; ++i) w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 6 && seen.edits.size() == 1; }));
    QCOMPARE(seen.refused.size(), std::size_t{1});
    QVERIFY2(seen.refused[0].second.find("joint=5") != std::string::npos, seen.refused[0].second.c_str());
    QCOMPARE(toText(seen.edits[0].event), std::string("@3 kick joint=1 size=0.1 duration=0.05"));
    QCOMPARE(seen.edits[0].text, std::string("kick on joint 2: 0.1 N·m for 0.05 s"));
    QVERIFY(seen.stops.empty());
    for (std::size_t k = 0; k < 6; ++k)
        for (int lane = 0; lane < 2; ++lane) QCOMPARE(sameRow(seen.frames[k].lane[lane], plain[k][lane]), k <= 3);
}

void TestSimulationWorker::editsBecomeEventsAtTheirSample()
{
    SimulationWorker w;
    const Scenario s = Scenario::paper("pendubot");
    QVERIFY(!w.load(s));
    Seen seen;
    for (int i = 0; i < 3; ++i) w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 3; }));
    ControllerParams p = s.lanes[1].params;
    p.k = 7.25;
    w.setParams(1, p);
    w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 4 && seen.edits.size() == 1; }));
    const AppliedEdit& e = seen.edits[0];
    // Before sample 3 (t = 3 ms): the fourth row is the first computed with it.
    QCOMPARE(e.event.sample, std::uint64_t{3});
    QCOMPARE(e.t, 3e-3);
    QCOMPARE(toText(e.event), std::string("@3 edit lanes=2 k=7.25"));
    QCOMPARE(e.text, std::string("HRFSMC: k = 7.25"));
    const Sample& row = seen.frames[3].lane[1];
    QCOMPARE(row.control.uReaching, -7.25 * row.control.surfaces.Sn / row.control.denominator);
    // Settings: t stays continuous across a new Ts, and the event says what changed.
    SimulationConfig c = s.sim;
    c.ts = 2e-3;
    w.setConfig(c);
    w.stepOnce();
    w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 6 && seen.edits.size() == 2; }));
    QCOMPARE(toText(seen.edits[1].event), std::string("@4 edit lanes=0 ts=0.002"));
    QCOMPARE(seen.edits[1].text, std::string("simulation: ts = 0.002"));
    QCOMPARE(seen.frames[4].lane[0].t, 4e-3);
    QCOMPARE(seen.frames[5].lane[0].t, 6e-3);
}

void TestSimulationWorker::onlyWhatChanged()
{
    SimulationWorker w;
    const Scenario s = Scenario::paper("pendubot");
    QVERIFY(!w.load(s));
    Seen seen;
    w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 1; }));
    // The same parameters again: nothing happened, nothing is recorded.
    w.setParams(0, s.lanes[0].params);
    w.setConfig(s.sim);
    // Both lanes the same change in one edit: one event for both.
    ControllerParams p0 = s.lanes[0].params, p1 = s.lanes[1].params;
    p0.eta = p1.eta = 2.0;
    p0.mismatch = p1.mismatch = MismatchTerm::None;
    w.setParams(SimulationWorker::LaneParams{p0, p1});
    // One lane, two names of its own.
    ControllerParams q = p1;
    q.fuzzy.k1 = 5.0;
    q.fuzzy.centres[3] = 0.1;
    w.pause();  // an ordered command between: the next edit is not folded into the one before
    w.setParams(1, q);
    w.stepOnce();
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 2 && seen.edits.size() == 2; }));
    QCOMPARE(toText(seen.edits[0].event), std::string("@1 edit lanes=3 eta=2 mismatch=none"));
    QCOMPARE(seen.edits[0].text, std::string("HRSMC, HRFSMC: eta = 2, mismatch = none"));
    QCOMPARE(toText(seen.edits[1].event), std::string("@1 edit lanes=2 k1=5 y4=0.1"));
}

void TestSimulationWorker::liveEditsReplayBitForBit_data()
{
    QTest::addColumn<QString>("plant");
    QTest::newRow("pendubot") << "pendubot";
    QTest::newRow("cart double pendulum") << "cart-double-pendulum";
}

void TestSimulationWorker::liveEditsReplayBitForBit()
{
    // As fast as possible, edits of both lanes and of the settings land wherever the simulation
    // thread happens to be; the recorded events say where, and a replay of the scenario with them
    // is the same run.
    QFETCH(QString, plant);
    const Scenario s = Scenario::paper(plant.toStdString());
    SimulationWorker w(512);  // a small ring: backpressure, nothing dropped
    QVERIFY(!w.load(s));
    w.setRate(0.0);
    w.run();
    Seen seen;
    ControllerParams p[2] = {s.lanes[0].params, s.lanes[1].params};
    SimulationConfig c = s.sim;
    for (int i = 0; i < 60; ++i) {
        const auto lane = static_cast<std::size_t>(i % 2);
        p[lane].k = 2.0 + 0.05 * i;
        if (i % 7 == 0)
            p[lane].mismatch = p[lane].mismatch == MismatchTerm::Sgn ? MismatchTerm::Sat : MismatchTerm::Sgn;
        w.setParams(lane, p[lane]);
        if (i % 10 == 5) {
            c.amplitude = 0.01 * i;
            c.ts = i % 20 == 5 ? 2e-3 : 1e-3;
            w.setConfig(c);
        }
        const std::size_t target = seen.frames.size() + 40;
        QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() >= target || !seen.stops.empty(); }));
    }
    w.pause();
    QVERIFY(waitFor([&] { return seen.take(w), !seen.status.running; }));
    seen.take(w);
    QVERIFY2(seen.stops.empty(), seen.stops.empty() ? "" : seen.stops[0].c_str());
    QCOMPARE(seen.status.dropped, std::uint64_t{0});
    QCOMPARE(seen.status.produced, std::uint64_t{seen.frames.size()});
    QVERIFY(seen.edits.size() >= 60);  // every edit changed something (k moves each time)

    EventLog log;
    for (const AppliedEdit& e : seen.edits) log.add(e.event);
    Scenario replay = s;
    replay.duration = seen.frames.back().lane[0].t;
    std::vector<std::array<Sample, 2>> rows;
    RunOptions options;
    options.events = &log;
    options.sink = [&](std::uint64_t, std::span<const Sample> r) { rows.push_back({r[0], r[1]}); };
    const RunResult result = runAndMeasure(replay, options);
    QVERIFY2(result.finished(), result.message.c_str());
    QCOMPARE(rows.size(), seen.frames.size());
    for (std::size_t k = 0; k < rows.size(); ++k)
        for (int lane = 0; lane < 2; ++lane)
            QVERIFY2(sameRow(rows[k][lane], seen.frames[k].lane[lane]),
                     qPrintable(QString("row %1 lane %2 (t = %3)").arg(k).arg(lane).arg(rows[k][lane].t)));
}

void TestSimulationWorker::fullSpeedToRealTimeDropsNothing()
{
    // As fast as possible the ring fills (the owner drains nothing); switched to 1× with the ring
    // still full, the worker waits for the owner to take that backlog instead of dropping the
    // samples it makes meanwhile. Later, at 1×, a full ring would drop: that is the owner's lag.
    // 512 samples: filled in well under a millisecond at full speed, and half a second at 1×, so
    // the owner's 5 ms polling, even when a loaded machine delays it tenfold, never lets the ring
    // fill at 1× (a ring of 64 did, once, on a machine running four builds: 39 dropped).
    constexpr std::size_t kRing = 512;
    SimulationWorker w(kRing);
    QVERIFY(!w.load(Scenario::paper("pendubot")));
    w.setRate(0.0);
    w.run();
    Seen seen;
    std::this_thread::sleep_for(200ms);  // the ring is full long before: the worker waits
    w.setRate(1.0);
    std::this_thread::sleep_for(100ms);  // 1× for 0.1 s before the owner looks: ~100 samples due
    const auto end = std::chrono::steady_clock::now() + 300ms;
    while (std::chrono::steady_clock::now() < end) {
        seen.take(w);
        std::this_thread::sleep_for(5ms);
    }
    w.pause();
    QVERIFY(waitFor([&] { return seen.take(w), !seen.status.running; }));
    QCOMPARE(seen.status.dropped, std::uint64_t{0});
    QVERIFY(seen.frames.size() > kRing + 100);            // the backlog, then the real-time samples
    for (std::size_t k = 1; k < seen.frames.size(); ++k)  // every sample, in order
        QCOMPARE(seen.frames[k].lane[0].t, static_cast<double>(k) * 1e-3);
}

void TestSimulationWorker::continueFromHereIsTheSameRun()
{
    // A live run with edits of both lanes and of Ts; then "continue from here" at a sample m in
    // the middle: the replay publishes exactly the first m + 1 rows of the live run (bit for bit),
    // reports the events up to m again, and the run it leaves behind is the one a batch run of the
    // scenario with those events has at m — stepping on from it gives that run's next rows.
    const Scenario s = Scenario::paper("cart-double-pendulum");
    SimulationWorker w(256);
    QVERIFY(!w.load(s));
    w.setRate(0.0);
    w.run();
    Seen live;
    ControllerParams p[2] = {s.lanes[0].params, s.lanes[1].params};
    SimulationConfig c = s.sim;
    for (int i = 0; i < 20; ++i) {
        const auto lane = static_cast<std::size_t>(i % 2);
        p[lane].eta = 0.5 + 0.1 * i;
        w.setParams(lane, p[lane]);
        if (i == 9) {
            c.ts = 2e-3;
            w.setConfig(c);
        }
        const std::size_t target = live.frames.size() + 30;
        QVERIFY(waitFor([&] { return live.take(w), live.frames.size() >= target || !live.stops.empty(); }));
    }
    w.pause();
    QVERIFY(waitFor([&] { return live.take(w), !live.status.running; }));
    live.take(w);
    QVERIFY(live.stops.empty());
    QVERIFY(live.edits.size() >= 20);
    EventLog log;
    for (const AppliedEdit& e : live.edits) log.add(e.event);

    const std::size_t m = live.frames.size() * 2 / 3;
    const double until = live.frames[m].lane[0].t;
    QVERIFY(!w.replay(s, log, until, false));
    Seen again;
    QVERIFY(waitFor([&] { return again.take(w), again.replayedTo.has_value(); }));
    again.take(w);
    QCOMPARE(*again.replayedTo, until);
    QCOMPARE(again.frames.size(), m + 1);
    for (std::size_t k = 0; k <= m; ++k)
        for (int lane = 0; lane < 2; ++lane)
            QVERIFY2(sameRow(again.frames[k].lane[lane], live.frames[k].lane[lane]), qPrintable(QString::number(k)));
    std::size_t before = 0;
    for (const Event& e : log.events()) before += e.sample <= m ? 1 : 0;
    QCOMPARE(again.edits.size(), before);
    QVERIFY(before > 0 && before < log.size());  // some edits before m, some after: a real cut

    // Paused at m: three steps on are the batch run's rows m + 1 … m + 3 with the events before m + 1.
    for (int i = 0; i < 3; ++i) w.stepOnce();
    QVERIFY(waitFor([&] { return again.take(w), again.frames.size() == m + 4; }));
    const EventLog cut = log.before(m + 1);
    std::vector<std::array<Sample, 2>> rows;
    RunOptions options;
    options.events = &cut;
    options.sink = [&](std::uint64_t, std::span<const Sample> r) { rows.push_back({r[0], r[1]}); };
    Scenario batch = s;
    batch.duration = again.frames.back().lane[0].t;
    const RunResult result = runAndMeasure(batch, options);
    QVERIFY2(result.finished(), result.message.c_str());
    QCOMPARE(rows.size(), m + 4);
    for (std::size_t k = 0; k < rows.size(); ++k)
        for (int lane = 0; lane < 2; ++lane)
            QVERIFY2(sameRow(rows[k][lane], again.frames[k].lane[lane]), qPrintable(QString::number(k)));
}

void TestSimulationWorker::aBadReplayIsRefused()
{
    SimulationWorker w;
    const Scenario s = Scenario::paper("pendubot");
    QVERIFY(w.replay(s, {}, -1.0, false).has_value());
    QVERIFY(w.replay(s, {}, std::numeric_limits<double>::quiet_NaN(), false).has_value());
    Scenario bad = s;
    bad.sim.ts = -1.0;
    QVERIFY(w.replay(bad, {}, 1.0, false).has_value());
}

void TestSimulationWorker::theInjectedClockPacesTheRun()
{
    // At 1× the sample at t is due at (t − t_anchor) / 1 on the worker's clock: a frozen clock
    // lets the first sample out and holds the next; moving it on by 10 ms lets exactly ten more out.
    std::atomic<std::int64_t> nowNs{1'000'000'000};
    SimulationWorker w(1024, [&] { return RealtimePacer::Nanos(nowNs.load()); });
    QVERIFY(!w.load(Scenario::paper("pendubot")));
    w.setRate(1.0);
    w.run();
    Seen seen;
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 1; }));
    std::this_thread::sleep_for(50ms);  // real time passes; the worker's clock does not
    seen.take(w);
    QCOMPARE(seen.frames.size(), std::size_t{1});
    nowNs += 10'000'000;
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 11; }));
    std::this_thread::sleep_for(50ms);
    seen.take(w);
    QCOMPARE(seen.frames.size(), std::size_t{11});
    QCOMPARE(seen.frames.back().lane[0].t, 0.01);
    w.pause();
}

void TestSimulationWorker::replacedRunsReportNothing()
{
    SimulationWorker w;
    const Scenario s = Scenario::paper("pendubot");
    QVERIFY(!w.load(s));
    w.setRate(0.0);
    w.run();
    Seen first;
    QVERIFY(waitFor([&] { return first.take(w), first.frames.size() > 100; }));
    ControllerParams p = s.lanes[0].params;
    p.k = 1.0;
    w.setParams(0, p);
    w.reset();  // frames and edit reports of the old run still waiting are dropped from here on
    Seen after;
    QVERIFY(waitFor([&] { return after.take(w), !after.frames.empty() && after.params[0]; }));
    QCOMPARE(after.frames.front().lane[0].t, 0.0);
    QVERIFY(after.frames.front().lane[0].x == s.x0);
    // The edit belongs to the run it was made in: the new run starts with it (the parameters
    // stay as edited) and no event of the old run is reported into the new one.
    QCOMPARE(after.params[0]->k, 1.0);
    w.pause();
    QVERIFY(waitFor([&] { return after.take(w), !after.status.running; }));
    QVERIFY2(after.edits.empty(), after.edits.empty() ? "" : after.edits[0].text.c_str());
}

void TestSimulationWorker::tooManyLanesAreRefused()
{
    SimulationWorker w;
    Scenario s = Scenario::paper("pendubot");
    s.lanes.push_back(s.lanes[0]);
    const auto why = w.load(s);
    QVERIFY(why);
    QVERIFY2(QString::fromStdString(*why).contains("at most 2"), why->c_str());
    s.lanes.resize(1);  // one lane is fine
    QVERIFY(!w.load(s));
    w.stepOnce();
    Seen seen;
    QVERIFY(waitFor([&] { return seen.take(w), seen.frames.size() == 1; }));
}

QTEST_APPLESS_MAIN(TestSimulationWorker)
#include "tst_simulationworker.moc"
