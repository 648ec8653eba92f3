// SPDX-License-Identifier: MIT
// The baseline controllers in closed loop and in detail: LQR, conventional SMC and super-twisting
// stabilise the Pendubot and the cart double pendulum from the paper's x0 with the disturbance
// on; super-twisting's integral lives in the simulator state (reset replays bit for bit, a
// replay from a mid-run copy is exact, v follows v' = k2 sgn(S_n) sample by sample); SMC's
// boundary layer is linear inside |s| < φ and the relay outside (values worked by hand).
#include "CoreTestTypes.h"
#include "Near.h"
#include "control/ConventionalSmc.h"
#include "control/SuperTwisting.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"
#include "sim/Simulator.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace hsmc::core;

namespace {

Scenario single(const char* plant, const char* controller)
{
    Scenario s = Scenario::paper(plant);
    s.lanes.resize(1);
    s.lanes[0].controller = controller;
    return s;
}

bool sameBits(const Sample& a, const Sample& b)
{
    return std::memcmp(&a.x, &b.x, sizeof a.x) == 0 && std::memcmp(&a.control.u, &b.control.u, sizeof(double)) == 0 &&
           std::memcmp(&a.t, &b.t, sizeof(double)) == 0;
}

std::vector<Sample> record(Simulator& sim, int samples)
{
    std::vector<Sample> out;
    std::vector<Sample> row(1);
    for (int k = 0; k < samples && sim.step(row); ++k) out.push_back(row[0]);
    return out;
}

}  // namespace

class TestBaselines : public QObject {
    Q_OBJECT
private slots:
    void stabilises_data();
    void stabilises();
    void superTwistingMemory();
    void superTwistingIntegral();
    void boundaryLayer();
    void kinds();
    void scenarioRefusesAnImpossibleGain();
};

void TestBaselines::stabilises_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    for (const char* plant : {"pendubot", "cart-double-pendulum"})
        for (const char* c : {"lqr", "smc", "super-twisting"})
            QTest::addRow("%s %s", plant, c) << QString(plant) << QString(c);
}

void TestBaselines::stabilises()
{
    // The paper's case (x0, duration: 5 s Pendubot, 6 s cart double pendulum), disturbance
    // ±0.1 on, the plant's default baseline gains. Settled: over the last second every position
    // (rad or m) stays within ±0.01 — ten times tighter than x0's 0.1.
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    const Scenario s = single(plant.toLatin1().constData(), controller.toLatin1().constData());
    QVERIFY(s.sim.disturbance && s.sim.amplitude == 0.1);
    Simulator sim = makeSimulator(s);
    const int n = sim.plant().subsystems();
    double worst = 0.0, start = 0.0;
    std::size_t rows = 0;
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> r) {
        ++rows;
        for (int i = 0; i < n; ++i) {
            if (r[0].t == 0.0) start = std::max(start, std::abs(r[0].x[2 * i]));
            if (r[0].t >= s.duration - 1.0) worst = std::max(worst, std::abs(r[0].x[2 * i]));
        }
    });
    QVERIFY2(sim.status() == RunStatus::Running, sim.message().c_str());
    QCOMPARE(rows, static_cast<std::size_t>(std::llround(s.duration / s.sim.ts)) + 1);
    HSMC_COMPARE_NEAR(start, 0.1, 1e-15);
    QVERIFY2(worst < 0.01, qPrintable(QString("largest |position| over the last second: %1").arg(worst)));
}

void TestBaselines::superTwistingMemory()
{
    Scenario s = single("pendubot", "super-twisting");
    Simulator sim = makeSimulator(s);
    QCOMPARE(sim.controller(0).memorySize(), 1);
    const auto first = record(sim, 2000);
    QCOMPARE(first.size(), std::size_t{2000});
    QVERIFY2(sim.state().lanes[0].memory.v[0] != 0.0, "the integral never moved: the test would prove nothing");

    sim.reset();
    QCOMPARE(sim.state().lanes[0].memory.v[0], 0.0);
    const auto again = record(sim, 1000);
    for (std::size_t k = 0; k < again.size(); ++k)
        QVERIFY2(sameBits(first[k], again[k]), qPrintable(QString::number(k)));

    // A copy at sample 1000 carries v; restoring it replays the second half exactly.
    const SimulatorState mid = sim.state();
    QVERIFY(mid.lanes[0].memory.v[0] != 0.0);
    const auto tail = record(sim, 1000);
    sim.restore(mid);
    const auto replay = record(sim, 1000);
    QCOMPARE(replay.size(), tail.size());
    for (std::size_t k = 0; k < tail.size(); ++k) {
        QVERIFY2(sameBits(tail[k], replay[k]), qPrintable(QString::number(k)));
        QVERIFY2(sameBits(tail[k], first[1000 + k]), qPrintable(QString::number(k)));
    }
}

void TestBaselines::superTwistingIntegral()
{
    // v(t_k) = Σ_{j<k} Ts·k2·sgn(S_n(t_j)) and u = [eq − k1 |S_n|^½ sgn(S_n) − v] / Σ alpha_i b_i:
    // rebuilt here from each sample's surfaces and f, b.
    const auto pl = makePlant("pendubot");
    const ControllerParams p = paperParams(*pl);
    const SuperTwisting st(p);
    ControllerMemory m;
    State x{0.1, 0.1, -0.1, -0.2, 0, 0};
    double v = 0.0;
    const double ts = 1e-3;
    for (int k = 0; k < 50; ++k) {
        const Dynamics fb = pl->dynamics(x);
        const ControlOutput out = st.step(x, fb, m, ts);
        const double a1 = p.lambda[0];  // alpha = (lambda1, 1)
        const double S = a1 * (p.c[0] * x[0] + x[1]) + (p.c[1] * x[2] + x[3]);
        const double eq = -(a1 * (p.c[0] * x[1] + fb.f[0]) + (p.c[1] * x[3] + fb.f[1]));
        const double den = a1 * fb.b[0] + fb.b[1];
        const double u = (eq - p.twisting.k1 * std::sqrt(std::abs(S)) * (S > 0 ? 1 : -1) - v) / den;
        HSMC_COMPARE_NEAR(out.surfaces.Sn, S, 1e-12);
        HSMC_COMPARE_NEAR(out.u, u, 1e-10 * (1 + std::abs(u)), QStringLiteral("k = %1").arg(k));
        v += ts * p.twisting.k2 * (S > 0 ? 1 : -1);
        HSMC_COMPARE_NEAR(m.v[0], v, 1e-12);
        // Move the state a little so S_n changes sign now and then.
        x[0] -= 0.004;
        x[3] += 0.003;
    }
    // compute() is the law with v = 0, its value at reset.
    ControllerMemory zero;
    const Dynamics fb = pl->dynamics(x);
    QCOMPARE(st.compute(x, fb).u, st.step(x, fb, zero, ts).u);
}

void TestBaselines::boundaryLayer()
{
    // Worked by hand: c = (2, 5), a = (1, 0.5), K = 2, φ = 0.1, f = (1, 2), b = (3, 4).
    ControllerParams p;
    p.n = 2;
    p.c = {2.0, 5.0, 0.0};
    p.lambda = {1.0, 0.0};
    p.smc.a = {1.0, 0.5, 0.0};
    p.smc.k = 2.0;
    p.smc.phi = 0.1;
    const ConventionalSmc smc(p);
    Dynamics fb;
    fb.f = {1.0, 2.0, 0.0};
    fb.b = {3.0, 4.0, 0.0};
    // x = (0.01, 0.02, −0.01, 0.03): s1 = 0.04, s2 = −0.02, s = 0.04 − 0.01 = 0.03 (inside).
    // Σ a b = 3 + 2 = 5; eq = −[(2·0.02 + 1) + 0.5·(5·0.03 + 2)] = −2.115 → u_eq = −0.423;
    // switching −K·(s/φ)/5 = −2·0.3/5 = −0.12; u = −0.543.
    const ControlOutput in = smc.compute(State{0.01, 0.02, -0.01, 0.03, 0, 0}, fb);
    HSMC_COMPARE_NEAR(in.surfaces.Sn, 0.03, 1e-15);
    HSMC_COMPARE_NEAR(in.denominator, 5.0, 1e-15);
    HSMC_COMPARE_NEAR(in.uEquivalent, -0.423, 1e-15);
    HSMC_COMPARE_NEAR(in.uSwitching, -0.12, 1e-15);
    HSMC_COMPARE_NEAR(in.u, -0.543, 1e-15);
    // Inside the layer the term is linear in s: x1 = 0.015 gives s = 0.04, switching −0.16.
    HSMC_COMPARE_NEAR(smc.compute(State{0.015, 0.02, -0.01, 0.03, 0, 0}, fb).uSwitching, -0.16, 1e-15);
    // Outside (s = 0.4 and s = −0.4) it is the relay ∓K/Σ a b = ∓0.4.
    HSMC_COMPARE_NEAR(smc.compute(State{0.1, 0.2, 0, 0, 0, 0}, fb).uSwitching, -0.4, 1e-15);
    HSMC_COMPARE_NEAR(smc.compute(State{-0.1, -0.2, 0, 0, 0, 0}, fb).uSwitching, 0.4, 1e-15);
    // Σ a b = 0 is reported, not divided by: b = (−2, 4) with a2 = 0.5.
    fb.b = {-2.0, 4.0, 0.0};
    QVERIFY(smc.compute(State{0.01, 0, 0, 0, 0, 0}, fb).singular);
}

void TestBaselines::kinds()
{
    const auto pl = makePlant("pendubot");
    const ControllerParams p = paperParams(*pl);
    for (const char* id : {"lqr", "smc", "super-twisting"}) {
        const auto c = makeController(id, p, *pl);
        QCOMPARE(c->id(), std::string_view(id));
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeController("pid", p, *pl));
}

void TestBaselines::scenarioRefusesAnImpossibleGain()
{
    // R = 1e-300 is a valid number but leaves no computable gain: the scenario is refused with
    // LQR's reason before anything runs (so nothing is written), never run with a bad gain.
    Scenario s = single("pendubot", "lqr");
    QVERIFY(!validate(s));
    s.lanes[0].params.lqr.r = 1e-300;
    QVERIFY(!validate(s.lanes[0].params));
    const auto why = validate(s);
    QVERIFY(why);
    QVERIFY2(why->starts_with("LQR: ") && why->find("LQR: LQR") == std::string::npos, why->c_str());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeSimulator(s));
}

QTEST_APPLESS_MAIN(TestBaselines)
#include "tst_baselines.moc"
