// SPDX-License-Identifier: MIT
// The true plant edited during a run (Simulator::setTruth, the true-plant names of an edit event,
// sim/EventLog.h): the facts checked come from outside the code —
// - causality: an edit at sample k leaves samples 0..k exactly as the run without it, and
//   from k on the run is the one of a plant that always had the new parameters, restarted from
//   the state it had at t_k (the plant is memoryless but for x);
// - replay: the event recorded for a live edit reproduces the live run bit for bit;
// - what cannot change within a run (a delay line's length) changes at the reset, and then
//   shifts the applied input by exactly N samples;
// - a lag switched on starts from the input the plant had (the lag's output is continuous);
// - an event's true-plant values apply all or nothing, and diff() turns one plant into another.
#include "CoreTestTypes.h"
#include "sim/EventEdits.h"
#include "sim/Scenario.h"
#include "sim/TruePlant.h"

#include <QTest>

using namespace hsmc::core;

namespace {

using Rows = std::vector<std::vector<Sample>>;  // rows[k][lane]

Rows runFor(Simulator& sim, std::uint64_t samples)
{
    Rows rows;
    std::vector<Sample> out(sim.lanes());
    for (std::uint64_t k = 0; k < samples && sim.step(out); ++k) rows.push_back(out);
    return rows;
}

bool same(const Sample& a, const Sample& b)
{
    return a.t == b.t && a.x == b.x && a.seen == b.seen && a.uApplied == b.uApplied && a.control.u == b.control.u &&
           a.effectiveMismatch == b.effectiveMismatch;
}

Event edit(std::uint64_t k, std::vector<Assignment> changes)
{
    Event e;
    e.sample = k;
    e.lanes = 0;
    e.changes = std::move(changes);
    return e;
}

}  // namespace

class TestTruePlantEdits : public QObject {
    Q_OBJECT
private slots:
    void plants_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("parameter");
        QTest::newRow("pendubot theta2") << "pendubot"
                                         << "theta2";
        QTest::newRow("cart m1") << "cart-double-pendulum"
                                 << "m1";
    }

    void liveErrorActsFromItsSampleOn_data() { plants_data(); }
    void liveErrorActsFromItsSampleOn()
    {
        QFETCH(QString, plant);
        QFETCH(QString, parameter);
        const Scenario s = Scenario::paper(plant.toStdString());
        constexpr std::uint64_t k = 700, more = 800;

        Simulator ideal = makeSimulator(s);
        const Rows base = runFor(ideal, k + more);

        Simulator live = makeSimulator(s);
        Rows rows = runFor(live, k);
        const SimulatorState atK = live.state();
        TruePlant t;
        t.error[parameter.toStdString()] = 0.1;
        live.setTruth(t);
        const Rows after = runFor(live, more);
        rows.insert(rows.end(), after.begin(), after.end());
        QCOMPARE(rows.size(), base.size());

        // Before the edit: today's run exactly; sample k (x(t_k), computed before the plant
        // moved under the new parameters) too; from k + 1 on the plant is another.
        for (std::uint64_t j = 0; j < k; ++j)
            for (std::size_t lane = 0; lane < s.lanes.size(); ++lane)
                QVERIFY2(same(rows[j][lane], base[j][lane]), qPrintable(QString("sample %1").arg(j)));
        QCOMPARE(rows[k][0].x, base[k][0].x);
        QCOMPARE(rows[k][0].control.u, base[k][0].control.u);
        QVERIFY(rows[k + 1][0].x != base[k + 1][0].x);

        // From k on: the plant that always had the error, restarted from x(t_k).
        Scenario erred = s;
        erred.truePlant = t;
        Simulator always = makeSimulator(erred);
        always.restore(atK);
        const Rows fromK = runFor(always, more);
        for (std::uint64_t j = 0; j < more; ++j)
            for (std::size_t lane = 0; lane < s.lanes.size(); ++lane)
                QVERIFY2(same(after[j][lane], fromK[j][lane]), qPrintable(QString("sample %1").arg(k + j)));

        // The same edit as an event of a log: bit for bit the live run.
        EventLog log;
        log.add(edit(k, diff(TruePlant{}, t)));
        Simulator replay = makeSimulator(s);
        Rows replayed;
        replay.run((k + more - 1) * s.sim.ts,
                   [&](std::uint64_t, std::span<const Sample> r) { replayed.emplace_back(r.begin(), r.end()); }, &log);
        QCOMPARE(replayed.size(), rows.size());
        for (std::size_t j = 0; j < rows.size(); ++j)
            for (std::size_t lane = 0; lane < s.lanes.size(); ++lane)
                QVERIFY2(same(replayed[j][lane], rows[j][lane]), qPrintable(QString("sample %1").arg(j)));
    }

    void delaysWaitForTheReset()
    {
        const Scenario s = Scenario::paper("pendubot");
        Simulator sim = makeSimulator(s);
        (void)runFor(sim, 100);
        TruePlant t;
        t.actuationDelay = 3;
        sim.setTruth(t);
        // Within the run the line has no length: the plant gets u at once.
        for (const auto& row : runFor(sim, 50)) QCOMPARE(row[0].uApplied, row[0].control.u);
        sim.reset();
        const Rows rows = runFor(sim, 200);
        for (std::size_t j = 0; j < rows.size(); ++j)
            QCOMPARE(rows[j][0].uApplied, j < 3 ? 0.0 : rows[j - 3][0].control.u);
    }

    void aLagSwitchedOnStartsFromTheHeldInput()
    {
        const Scenario s = Scenario::paper("cart-double-pendulum");
        Simulator sim = makeSimulator(s);
        const Rows before = runFor(sim, 300);
        TruePlant t;
        t.lag = 0.002;
        sim.setTruth(t);
        const Rows after = runFor(sim, 2);
        // u_a(t_k) = the input held over the last sample; one sample later the lag's exact step
        // u_a(t_{k+1}) = u_k + (u_a(t_k) − u_k)·e^{−Ts/τ}.
        const double ua = before.back()[0].control.u, uk = after[0][0].control.u;
        QCOMPARE(after[0][0].uApplied, ua);
        QVERIFY(std::abs(after[1][0].uApplied - (uk + (ua - uk) * std::exp(-s.sim.ts / t.lag))) <=
                1e-12 * std::max(1.0, std::abs(uk)));
    }

    void realisticAndBackIsIdealAgain()
    {
        // Ideal → an erred, rubbing, limited plant → ideal: from then on the plant is the model
        // again, so the run goes on as an ideal run restarted from the state it reached.
        const Scenario s = Scenario::paper("pendubot");
        Simulator sim = makeSimulator(s);
        (void)runFor(sim, 200);
        TruePlant t;
        t.error["theta3"] = 0.1;
        t.friction.viscous[0] = 0.001;
        t.uMax = 5.0;
        sim.setTruth(t);
        (void)runFor(sim, 200);
        sim.setTruth(TruePlant{});
        const SimulatorState at = sim.state();
        const Rows after = runFor(sim, 300);
        Simulator ideal = makeSimulator(s);
        ideal.restore(at);
        const Rows expected = runFor(ideal, 300);
        for (std::size_t j = 0; j < after.size(); ++j) QVERIFY(same(after[j][1], expected[j][1]));
    }

    void eventValuesApplyAllOrNothing()
    {
        std::vector<ControllerParams> lanes;
        SimulationConfig config;
        TruePlant t;
        const Event e = edit(0, {{"err.m1", "0.1"},
                                 {"fric.v3", "0.5"},
                                 {"fric.c3", "0.2"},
                                 {"u_max", "50"},
                                 {"lag", "0.002"},
                                 {"measurement", "quantised"},
                                 {"counts_per_rev", "16384"},
                                 {"sigma2", "0.01"},
                                 {"actuation_delay", "1"},
                                 {"amplitude", "0.05"}});
        QVERIFY(!applyEdit(e, lanes, config, t));
        QCOMPARE(t.error.at("m1"), 0.1);
        QCOMPARE(t.friction.viscous[2], 0.5);
        QCOMPARE(t.friction.coulomb[2], 0.2);
        QCOMPARE(t.uMax, 50.0);
        QCOMPARE(t.lag, 0.002);
        QCOMPARE(t.measurement, Measurement::Quantised);
        QCOMPARE(t.countsPerRev, 16384.0);
        QCOMPARE(t.noiseSigma[1], 0.01);
        QCOMPARE(t.actuationDelay, 1);
        QCOMPARE(config.amplitude, 0.05);

        // One bad value anywhere: nothing of the event, neither the true plant nor the settings.
        const TruePlant held = t;
        const SimulationConfig heldConfig = config;
        for (const auto& bad : std::vector<Assignment>{
                 {"lag", "fast"}, {"measurement", "sonar"}, {"actuation_delay", "1001"}, {"fric.v9", "1"}}) {
            const auto why = applyEdit(edit(7, {{"u_max", "1"}, {"amplitude", "0.2"}, bad}), lanes, config, t);
            QVERIFY2(why && why->find("@7") != std::string::npos, bad.name.c_str());
            QVERIFY(t == held);
            QVERIFY(config.amplitude == heldConfig.amplitude);
        }
    }

    void aRefusedValueStopsTheRunAndChangesNothing()
    {
        // A negative lag, or an error that leaves no mass, is the plant's to refuse.
        for (const auto& bad : std::vector<Assignment>{{"lag", "-0.001"}, {"err.m1", "-1"}, {"err.mass", "0.1"}}) {
            Simulator sim = makeSimulator(Scenario::paper("cart-double-pendulum"));
            (void)runFor(sim, 10);
            QVERIFY(!sim.apply(edit(10, {bad})));
            QCOMPARE(sim.status(), RunStatus::Refused);
            QVERIFY2(sim.truth() == TruePlant{}, bad.name.c_str());
        }
        Simulator sim = makeSimulator(Scenario::paper("pendubot"));
        TruePlant t;
        t.lag = -1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sim.setTruth(t));
        QVERIFY(sim.truth() == TruePlant{});
    }

    void diffTurnsOnePlantIntoAnother()
    {
        TruePlant a, b;
        a.error["m1"] = 0.1;
        a.friction.viscous[0] = 0.001;
        a.measurement = Measurement::Noise;
        a.noiseSigma[0] = 1e-3;
        b.error["l2"] = -0.05;
        b.uMax = 20.0;
        b.lag = 0.003;
        b.measurementDelay = 2;
        b.measurement = Measurement::Quantised;
        b.countsPerMetre = 2e4;
        std::vector<ControllerParams> lanes;
        SimulationConfig config;
        TruePlant x = a;
        QVERIFY(!applyEdit(edit(0, diff(a, b)), lanes, config, x));
        // Every value of b; an error b does not list is zero (m1 was one of a's).
        QCOMPARE(x.error.at("m1"), 0.0);
        x.error.erase("m1");
        QVERIFY(x == b);
        QVERIFY(diff(b, b).empty());
        QCOMPARE(valueOf(b, "u_max"), std::string("20"));
        QCOMPARE(valueOf(b, "measurement"), std::string("quantised"));
        QCOMPARE(valueOf(b, "err.m2"), std::string("0"));
    }
};

QTEST_APPLESS_MAIN(TestTruePlantEdits)
#include "tst_trueplantedits.moc"
