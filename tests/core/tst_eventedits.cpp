// SPDX-License-Identifier: MIT
// Edit events as changes of values (sim/EventEdits.h), and the Simulator applying an event log as
// it runs: all or nothing, refused events stop the run with a message, and a log of the edits a
// live run received replays that run bit for bit.
#include "CoreTestTypes.h"
#include "sim/EventEdits.h"
#include "sim/Scenario.h"

#include <QtTest>

#include <cstring>

using namespace hsmc::core;

namespace {

Event edit(std::uint64_t k, std::uint32_t lanes, std::vector<Assignment> changes)
{
    Event e;
    e.sample = k;
    e.kind = EventKind::Edit;
    e.lanes = lanes;
    e.changes = std::move(changes);
    return e;
}

bool sameBits(const ControllerParams& a, const ControllerParams& b)
{
    for (const auto& name : parameterNames(a.n)) {
        const double x = *getParameter(a, name), y = *getParameter(b, name);
        if (std::memcmp(&x, &y, sizeof x) != 0) return false;
    }
    return a.mismatch == b.mismatch && a.n == b.n;
}

bool sameRow(const Sample& a, const Sample& b)
{
    return std::memcmp(&a.t, &b.t, sizeof a.t) == 0 && std::memcmp(a.x.data(), b.x.data(), sizeof a.x) == 0 &&
           std::memcmp(a.d.data(), b.d.data(), sizeof a.d) == 0 &&
           std::memcmp(&a.control.u, &b.control.u, sizeof a.control.u) == 0;
}

using Rows = std::vector<std::vector<Sample>>;

}  // namespace

class TestEventEdits : public QObject {
    Q_OBJECT
private slots:
    void laneParameters();
    void refusedEditsChangeNothing_data();
    void refusedEditsChangeNothing();
    void peaksMayCrossInOneEdit();
    void simulationSettings();
    void refusedSettings_data();
    void refusedSettings();
    void diffAppliesBackExactly();
    void recordedEditsReplayExactly();
    void refusedEventStopsTheRun();
    void eventsOfOneSampleApplyInOrder();
    void pastEventsAreHistory();
    void settingsReadBackAsTheirEventText();
};

void TestEventEdits::laneParameters()
{
    const Scenario s = Scenario::paper("pendubot");
    std::vector<ControllerParams> lanes{s.lanes[0].params, s.lanes[1].params};
    SimulationConfig c;
    QVERIFY(!applyEdit(edit(5, 2, {{"k", "7.25"}, {"mismatch", "sat"}, {"y3", "0.5"}}), lanes, c));
    QCOMPARE(lanes[1].k, 7.25);
    QVERIFY(lanes[1].mismatch == MismatchTerm::Sat);
    QCOMPARE(lanes[1].fuzzy.centres[2], 0.5);
    QVERIFY(sameBits(lanes[0], s.lanes[0].params));  // lane 0 is not in the mask
    QVERIFY(!applyEdit(edit(5, 3, {{"c1", "6"}}), lanes, c));
    QCOMPARE(lanes[0].c[0], 6.0);
    QCOMPARE(lanes[1].c[0], 6.0);
}

void TestEventEdits::refusedEditsChangeNothing_data()
{
    QTest::addColumn<quint32>("mask");
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("negative centre, last of two changes") << 3u << "y1"
                                                          << "-1"
                                                          << "y1";
    QTest::newRow("unknown name") << 1u << "gain"
                                  << "1"
                                  << "gain";
    QTest::newRow("not a number") << 2u << "k"
                                  << "fast"
                                  << "k";
    QTest::newRow("bad mismatch") << 1u << "mismatch"
                                  << "tanh"
                                  << "sgn, sat or none";
    QTest::newRow("lane 3 of 2") << 4u << "k"
                                 << "1"
                                 << "lane";
}

void TestEventEdits::refusedEditsChangeNothing()
{
    QFETCH(quint32, mask);
    QFETCH(QString, name);
    QFETCH(QString, value);
    QFETCH(QString, mentions);
    const Scenario s = Scenario::paper("pendubot");
    std::vector<ControllerParams> lanes{s.lanes[0].params, s.lanes[1].params};
    SimulationConfig c;
    // A valid change first: it must not survive the refusal of the second.
    const auto why = applyEdit(edit(42, mask, {{"k", "9"}, {name.toStdString(), value.toStdString()}}), lanes, c);
    QVERIFY(why);
    QVERIFY2(QString::fromStdString(*why).contains(mentions), why->c_str());
    QVERIFY2(QString::fromStdString(*why).contains("@42"), why->c_str());
    QVERIFY(sameBits(lanes[0], s.lanes[0].params));
    QVERIFY(sameBits(lanes[1], s.lanes[1].params));
}

void TestEventEdits::peaksMayCrossInOneEdit()
{
    // Peaks −0.667, −0.333 moved to −0.2, −0.1: one at a time the first would pass the second
    // (refused), together they stay increasing.
    ControllerParams p = Scenario::paper("pendubot").lanes[1].params;
    std::vector<ControllerParams> lanes{p};
    SimulationConfig c;
    QVERIFY(setParameter(p, "p2", -0.2));  // alone: refused
    QVERIFY(!applyEdit(edit(0, 1, {{"p2", "-0.2"}, {"p3", "-0.1"}}), lanes, c));
    QCOMPARE(lanes[0].fuzzy.peaks[1], -0.2);
    QCOMPARE(lanes[0].fuzzy.peaks[2], -0.1);
}

void TestEventEdits::simulationSettings()
{
    std::vector<ControllerParams> lanes;
    SimulationConfig c;
    QVERIFY(!applyEdit(edit(0, 0,
                            {{"ts", "0.002"},
                             {"substeps", "2"},
                             {"integrator", "controlled"},
                             {"abs_tol", "1e-9"},
                             {"rel_tol", "1e-8"},
                             {"disturbance", "off"},
                             {"amplitude", "0.3"},
                             {"seed", "18446744073709551615"},
                             {"divergence_limit", "50"},
                             {"angle_limit", "1"},
                             {"track_limit", "0.5"}}),
                       lanes, c));
    QCOMPARE(c.ts, 0.002);
    QCOMPARE(c.substeps, 2);
    QVERIFY(c.integrator == Integrator::Controlled);
    QCOMPARE(c.absTol, 1e-9);
    QCOMPARE(c.relTol, 1e-8);
    QCOMPARE(c.disturbance, false);
    QCOMPARE(c.amplitude, 0.3);
    QCOMPARE(c.seed, std::uint64_t{18446744073709551615ULL});
    QCOMPARE(c.divergenceLimit, 50.0);
    QCOMPARE(c.angleLimit, 1.0);
    QCOMPARE(c.trackLimit, 0.5);
    QVERIFY(!applyEdit(edit(0, 0, {{"integrator", "rk4"}, {"disturbance", "on"}}), lanes, c));
    QVERIFY(c.integrator == Integrator::Rk4);
    QCOMPARE(c.disturbance, true);
}

void TestEventEdits::refusedSettings_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("value");
    QTest::newRow("ts 0") << "ts"
                          << "0";
    QTest::newRow("ts text") << "ts"
                             << "fast";
    QTest::newRow("substeps 0") << "substeps"
                                << "0";
    QTest::newRow("substeps 1.5") << "substeps"
                                  << "1.5";
    QTest::newRow("seed -1") << "seed"
                             << "-1";
    QTest::newRow("integrator euler") << "integrator"
                                      << "euler";
    QTest::newRow("disturbance yes") << "disturbance"
                                     << "yes";
    QTest::newRow("angle_limit 0") << "angle_limit"
                                   << "0";
    QTest::newRow("unknown") << "gravity"
                             << "9.81";
}

void TestEventEdits::refusedSettings()
{
    QFETCH(QString, name);
    QFETCH(QString, value);
    std::vector<ControllerParams> lanes;
    SimulationConfig c;
    const auto why = applyEdit(edit(3, 0, {{"amplitude", "0.5"}, {name.toStdString(), value.toStdString()}}), lanes, c);
    QVERIFY(why);
    QVERIFY2(QString::fromStdString(*why).contains(name, Qt::CaseInsensitive), why->c_str());
    QCOMPARE(c.amplitude, SimulationConfig{}.amplitude);  // the valid first change did not stay
    // A kick is not an edit.
    Event kick;
    kick.kind = EventKind::Kick;
    QVERIFY(applyEdit(kick, lanes, c));
}

void TestEventEdits::diffAppliesBackExactly()
{
    const ControllerParams before = Scenario::paper("cart-double-pendulum").lanes[0].params;
    ControllerParams after = before;
    after.c[1] = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits to come back
    after.lambda[1] = -1e-7;
    after.fuzzy.centres[6] = 0.0;
    after.fuzzy.k1 = 5.0;
    after.mismatch = MismatchTerm::None;
    const auto changes = diff(before, after);
    const std::vector<Assignment> expected{
        {"c2", "0.30000000000000004"}, {"lambda2", "-1e-07"}, {"k1", "5"}, {"y7", "0"}, {"mismatch", "none"}};
    QCOMPARE(changes, expected);
    std::vector<ControllerParams> lanes{before};
    SimulationConfig c;
    QVERIFY(!applyEdit(edit(0, 1, changes), lanes, c));
    QVERIFY(sameBits(lanes[0], after));
    QVERIFY(diff(after, after).empty());

    SimulationConfig a, b;
    b.ts = 1.0 / 3.0;
    b.seed = 99;
    b.disturbance = false;
    b.trackLimit = 2.5;
    const auto settings = diff(a, b);
    QCOMPARE(settings.size(), std::size_t{4});
    QVERIFY(!applyEdit(edit(0, 0, settings), lanes, a));
    QCOMPARE(a.ts, 1.0 / 3.0);
    QCOMPARE(a.seed, std::uint64_t{99});
    QVERIFY(!a.disturbance);
    QCOMPARE(a.trackLimit, 2.5);
}

void TestEventEdits::recordedEditsReplayExactly()
{
    // Live: edits made between step() calls. Replay: the same edits as a log given to run().
    const Scenario s = Scenario::paper("pendubot");
    Simulator live = makeSimulator(s);
    Rows a(2);
    std::vector<Sample> rows(2);
    auto steps = [&](int count) {
        for (int i = 0; i < count; ++i) {
            QVERIFY(live.step(rows));
            for (int l = 0; l < 2; ++l) a[l].push_back(rows[l]);
        }
    };
    EventLog log;
    steps(100);
    ControllerParams p = live.controller(0).params();
    p.k = 7.0;
    p.mismatch = MismatchTerm::Sat;
    log.add(edit(live.sampleIndex(), 1, diff(live.controller(0).params(), p)));
    live.setParams(0, p);
    steps(50);
    SimulationConfig c = live.config();
    c.ts = 2e-3;
    c.amplitude = 0.02;
    log.add(edit(live.sampleIndex(), 0, diff(live.config(), c)));
    live.setConfig(c);
    steps(100);
    QCOMPARE(toText(log.events()[0]), std::string("@100 edit lanes=1 k=7 mismatch=sat"));
    QCOMPARE(toText(log.events()[1]), std::string("@150 edit lanes=0 ts=0.002 amplitude=0.02"));

    // The log through its text form, as a recording or a preset would carry it.
    EventLog parsed;
    for (const Event& e : log.events()) parsed.add(*parseEvent(toText(e)));
    Simulator replay = makeSimulator(s);
    Rows b(2);
    replay.run(
        a[0].back().t,
        [&](std::uint64_t, std::span<const Sample> r) {
            for (int l = 0; l < 2; ++l) b[l].push_back(r[l]);
        },
        &parsed);
    QVERIFY2(replay.status() == RunStatus::Running, replay.message().c_str());
    QCOMPARE(b[0].size(), a[0].size());
    for (int l = 0; l < 2; ++l)
        for (std::size_t k = 0; k < a[l].size(); ++k)
            QVERIFY2(sameRow(a[l][k], b[l][k]), qPrintable(QString("lane %1 row %2").arg(l).arg(k)));
    QCOMPARE(replay.controller(0).params().k, 7.0);
    QCOMPARE(replay.controller(1).params().k, s.lanes[1].params.k);
    // Without the log the run is another one from row 100 on.
    Simulator plain = makeSimulator(s);
    std::vector<Sample> q(2);
    for (int k = 0; k <= 100; ++k) QVERIFY(plain.step(q));
    QVERIFY(!sameRow(q[0], a[0][100]));
}

void TestEventEdits::refusedEventStopsTheRun()
{
    const Scenario s = Scenario::paper("pendubot");
    EventLog log;
    log.add(edit(10, 3, {{"eta", "2"}, {"k", "-1"}}));
    Simulator sim = makeSimulator(s);
    std::size_t rows = 0;
    sim.run(
        1.0, [&](std::uint64_t, std::span<const Sample>) { ++rows; }, &log);
    QCOMPARE(rows, std::size_t{10});  // samples 0..9; the event stands before sample 10
    QVERIFY(sim.status() == RunStatus::Refused);
    QVERIFY2(QString::fromStdString(sim.message()).contains("@10") &&
                 QString::fromStdString(sim.message()).contains("k must be"),
             sim.message().c_str());
    QCOMPARE(sim.controller(0).params().eta, s.lanes[0].params.eta);  // never half-applied
}

void TestEventEdits::eventsOfOneSampleApplyInOrder()
{
    const Scenario s = Scenario::paper("pendubot");
    EventLog log;
    log.add(edit(3, 1, {{"k", "1"}}));
    log.add(edit(3, 1, {{"k", "2"}}));
    Simulator sim = makeSimulator(s);
    std::vector<double> k;
    sim.run(
        0.005, [&](std::uint64_t, std::span<const Sample>) { k.push_back(sim.controller(0).params().k); }, &log);
    QCOMPARE(k.size(), std::size_t{6});
    QCOMPARE(k[2], s.lanes[0].params.k);
    QCOMPARE(k[3], 2.0);
}

void TestEventEdits::pastEventsAreHistory()
{
    // A run continued from sample 20 skips events stamped before it.
    const Scenario s = Scenario::paper("pendubot");
    EventLog log;
    log.add(edit(5, 1, {{"k", "1"}}));
    log.add(edit(25, 1, {{"k", "2"}}));
    Simulator sim = makeSimulator(s);
    std::vector<Sample> rows(2);
    for (int k = 0; k < 20; ++k) QVERIFY(sim.step(rows));
    std::vector<std::uint64_t> seen;
    std::vector<double> gains;
    sim.run(
        0.03,
        [&](std::uint64_t k, std::span<const Sample>) {
            seen.push_back(k);
            gains.push_back(sim.controller(0).params().k);
        },
        &log);
    QCOMPARE(seen.front(), std::uint64_t{20});
    QCOMPARE(seen.back(), std::uint64_t{30});
    QCOMPARE(gains[4], s.lanes[0].params.k);  // sample 24: the event of sample 5 never applied
    QCOMPARE(gains[5], 2.0);                  // sample 25
}

void TestEventEdits::settingsReadBackAsTheirEventText()
{
    // The values the edit marks show as "before": the settings' own text, as an event writes it.
    SimulationConfig c;
    c.ts = 2e-3;
    c.substeps = 4;
    c.integrator = Integrator::Controlled;
    c.disturbance = false;
    c.amplitude = 0.25;
    c.seed = 7;
    QCOMPARE(valueOf(c, "ts"), std::string("0.002"));
    QCOMPARE(valueOf(c, "substeps"), std::string("4"));
    QCOMPARE(valueOf(c, "integrator"), std::string("controlled"));
    QCOMPARE(valueOf(c, "disturbance"), std::string("off"));
    QCOMPARE(valueOf(c, "amplitude"), std::string("0.25"));
    QCOMPARE(valueOf(c, "seed"), std::string("7"));
    QCOMPARE(valueOf(c, "angle_limit"), std::string("1.5707963267948966"));  // π/2, the default
    QCOMPARE(valueOf(c, "err.m1"), std::string("?"));                        // a true-plant name, not a setting
    QCOMPARE(valueOf(c, "nonsense"), std::string("?"));
}

QTEST_APPLESS_MAIN(TestEventEdits)
#include "tst_eventedits.moc"
