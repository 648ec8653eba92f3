// SPDX-License-Identifier: MIT
// Kicks (sim/KickPulse.h): a generalised force pulse Q on one coordinate of every lane's plant.
// Checked against impulse–momentum: from rest at the upright equilibrium with u = 0, a pulse Q for
// τ changes the rates by M(x0)⁻¹ Q τ (gravity adds only O(ω² τ²) to it over so short a push), with
// M(x0) written out by hand for the Pendubot from its inertias θ1 … θ3.
#include "CoreTestTypes.h"
#include "Near.h"
#include "sim/KickPulse.h"
#include "sim/Scenario.h"

#include <Eigen/Dense>

#include <QtTest>

#include <cstring>

using namespace hsmc::core;

namespace {

// A law that never pushes: u = 0, so the only force on the plant is the kick (and gravity).
class Coast final : public SlidingModeController {
public:
    using SlidingModeController::SlidingModeController;
    std::string_view id() const override { return "hrsmc"; }
    std::string_view displayName() const override { return "coast"; }
    double switchingGain(double) const override { return 0.0; }
    ControlOutput step(const State&, const Dynamics&, ControllerMemory&, double) const override { return {}; }
};

Simulator coasting(const std::string& plantId, std::size_t lanes = 2)
{
    const auto plant = makePlant(plantId);
    std::vector<std::unique_ptr<SlidingModeController>> laws;
    for (std::size_t i = 0; i < lanes; ++i) laws.push_back(std::make_unique<Coast>(paperParams(*plant)));
    SimulationConfig c;
    c.disturbance = false;
    return Simulator(plant, std::move(laws), c, State{});
}

Event kick(std::uint64_t k, int joint, double size, double duration)
{
    Event e;
    e.sample = k;
    e.kind = EventKind::Kick;
    e.joint = joint;
    e.size = size;
    e.duration = duration;
    return e;
}

using Trace = std::vector<std::vector<Sample>>;  // [lane][k]

Trace record(Simulator& sim, double duration, const EventLog* log = nullptr)
{
    Trace trace(sim.lanes());
    sim.run(
        duration,
        [&](std::uint64_t, std::span<const Sample> rows) {
            for (std::size_t l = 0; l < rows.size(); ++l) trace[l].push_back(rows[l]);
        },
        log);
    return trace;
}

// x(t_k) and u(t_k): what the plant did and what the law answered.
bool sameBits(const Sample& a, const Sample& b)
{
    return std::memcmp(&a.x, &b.x, sizeof a.x) == 0 && std::memcmp(&a.control.u, &b.control.u, sizeof(double)) == 0;
}

// The first row at which two traces of one lane differ (size when they never do).
std::size_t firstDifference(const std::vector<Sample>& a, const std::vector<Sample>& b)
{
    std::size_t k = 0;
    while (k < a.size() && k < b.size() && sameBits(a[k], b[k])) ++k;
    return k;
}

}  // namespace

class TestKick : public QObject {
    Q_OBJECT
private slots:
    void impulseChangesRatesByInverseMassTimesImpulse_data();
    void impulseChangesRatesByInverseMassTimesImpulse();
    void bothLanesFromTheSameSample_data();
    void bothLanesFromTheSameSample();
    void zeroKickLeavesTheTraceBitIdentical();
    void badKicksAreRefused_data();
    void badKicksAreRefused();
    void resetClearsAndStateCarriesThePulse();
    void describedForPeople();
};

void TestKick::impulseChangesRatesByInverseMassTimesImpulse_data()
{
    QTest::addColumn<std::string>("plant");
    QTest::addColumn<int>("joint");
    QTest::addColumn<double>("size");
    // Pendubot, M(x0) at q2 = 0 by hand: [[θ1 + θ2 + 2θ3, θ2 + θ3], [θ2 + θ3, θ2]].
    QTest::newRow("pendubot, torque on joint 1") << std::string("pendubot") << 0 << 0.2;
    QTest::newRow("pendubot, torque on joint 2 moves both links") << std::string("pendubot") << 1 << -0.1;
    QTest::newRow("cart pendulum, joint 2") << std::string("cart-double-pendulum") << 0 << 0.05;
    QTest::newRow("cart pendulum, joint 1") << std::string("cart-double-pendulum") << 1 << -0.1;
    QTest::newRow("cart pendulum, force on the cart") << std::string("cart-double-pendulum") << 2 << 2.0;
}

void TestKick::impulseChangesRatesByInverseMassTimesImpulse()
{
    QFETCH(std::string, plant);
    QFETCH(int, joint);
    QFETCH(double, size);
    Simulator sim = coasting(plant);
    const int n = sim.plant().subsystems();
    // 5 samples at Ts = 1 ms: gravity's share of the rate change is ~ω²τ²/6 of it (below 0.5 %).
    constexpr double tau = 0.005;
    constexpr std::size_t samples = 5;
    constexpr std::uint64_t k = 5;
    EventLog log;
    log.add(kick(k, joint, size, tau));
    const Trace trace = record(sim, 0.1, &log);
    QCOMPARE(sim.status(), RunStatus::Running);

    Eigen::MatrixXd M(n, n);
    if (plant == "pendubot") {
        const double t1 = 0.0308, t2 = 0.0106, t3 = 0.0095;  // the Pendubot's inertias, kg·m²
        M << t1 + t2 + 2 * t3, t2 + t3, t2 + t3, t2;
    } else {
        const auto m = sim.plant().massMatrix(State{});
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c) M(r, c) = m[r * n + c];
    }
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(n);
    Q[joint] = size;
    const Eigen::VectorXd dv = M.inverse() * Q * tau;

    for (std::size_t lane = 0; lane < 2; ++lane) {
        const auto& rows = trace[lane];
        // At rest until the pulse: row k is still x0 (the push acts over [t_k, t_k + τ)).
        for (std::size_t j = 0; j <= k; ++j) QCOMPARE(rows[j].x, State{});
        QVERIFY(rows[k + 1].x != State{});
        const State& after = rows[k + samples].x;  // t_k + τ
        for (int i = 0; i < n; ++i)
            HSMC_COMPARE_NEAR(after[2 * i + 1], dv[i], 1e-2 * dv.norm(), QString("rate of x%1").arg(2 * i + 1));
    }
    // Every rate the inverse mass matrix couples moves, not only the kicked one.
    for (int i = 0; i < n; ++i)
        if (std::abs(dv[i]) > 1e-6) QVERIFY(std::abs(trace[0][k + samples].x[2 * i + 1]) > 0.5 * std::abs(dv[i]));
}

void TestKick::bothLanesFromTheSameSample_data()
{
    QTest::addColumn<std::string>("plant");
    QTest::addColumn<bool>("real");
    QTest::newRow("pendubot") << std::string("pendubot") << false;
    QTest::newRow("cart pendulum") << std::string("cart-double-pendulum") << false;
    QTest::newRow("pendubot, friction and actuator lag") << std::string("pendubot") << true;
}

void TestKick::bothLanesFromTheSameSample()
{
    // HRSMC and HRFSMC side by side: a kick at sample 300 leaves rows 0 … 300 of both lanes bit for
    // bit as without it, and changes both from row 301 (the first state after the push) on. Row 300
    // already tells the model misses the push (Sample::effectiveMismatch: it is in the plant's
    // accelerations over that sample).
    QFETCH(std::string, plant);
    QFETCH(bool, real);
    Scenario s = Scenario::paper(plant);
    if (real) {
        s.truePlant.friction.viscous[0] = 0.001;
        s.truePlant.lag = 0.005;
    }
    const int joint = s.plant == "pendubot" ? 1 : 2;
    EventLog log;
    log.add(kick(300, joint, joint == 2 ? 5.0 : 0.1, 0.05));  // both controllers recover from these
    Simulator plain = makeSimulator(s), kicked = makeSimulator(s);
    const Trace a = record(plain, 1.0);
    const Trace b = record(kicked, 1.0, &log);
    QCOMPARE(a[0].size(), std::size_t{1001});
    for (std::size_t lane = 0; lane < 2; ++lane) {
        QCOMPARE(b[lane].size(), a[lane].size());
        QCOMPARE(firstDifference(a[lane], b[lane]), std::size_t{301});
        QCOMPARE(a[lane][299].effectiveMismatch, b[lane][299].effectiveMismatch);
        QVERIFY(a[lane][300].effectiveMismatch != b[lane][300].effectiveMismatch);
    }
    // And a replay of the same log is the same run, bit for bit.
    Simulator again = makeSimulator(s);
    const Trace c = record(again, 1.0, &log);
    for (std::size_t lane = 0; lane < 2; ++lane) QCOMPARE(firstDifference(b[lane], c[lane]), b[lane].size());
}

void TestKick::zeroKickLeavesTheTraceBitIdentical()
{
    // A kick of size 0 goes through the kick's integration path and adds nothing.
    for (const char* plant : {"pendubot", "cart-double-pendulum"}) {
        const Scenario s = Scenario::paper(plant);
        EventLog log;
        log.add(kick(100, 0, 0.0, 0.2));
        log.add(kick(400, 1, 0.0, 0.05));
        Simulator plain = makeSimulator(s), kicked = makeSimulator(s);
        const Trace a = record(plain, 1.0);
        const Trace b = record(kicked, 1.0, &log);
        for (std::size_t lane = 0; lane < 2; ++lane) QCOMPARE(firstDifference(a[lane], b[lane]), a[lane].size());
    }
}

void TestKick::badKicksAreRefused_data()
{
    QTest::addColumn<int>("joint");
    QTest::addColumn<double>("size");
    QTest::addColumn<double>("duration");
    QTest::addColumn<QString>("says");
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("no joint 3 on the Pendubot") << 2 << 1.0 << 0.05 << "joint=2";
    QTest::newRow("negative joint") << -1 << 1.0 << 0.05 << "joint=-1";
    QTest::newRow("nan size") << 0 << std::nan("") << 0.05 << "size";
    QTest::newRow("infinite size") << 0 << inf << 0.05 << "size";
    QTest::newRow("zero duration") << 0 << 1.0 << 0.0 << "duration";
    QTest::newRow("negative duration") << 0 << 1.0 << -0.05 << "duration";
    QTest::newRow("an hour") << 0 << 1.0 << 3600.0 << "duration";
    QTest::newRow("shorter than half a sample") << 0 << 1.0 << 0.0004 << "half a sample";
}

void TestKick::badKicksAreRefused()
{
    QFETCH(int, joint);
    QFETCH(double, size);
    QFETCH(double, duration);
    QFETCH(QString, says);
    Simulator sim = makeSimulator(Scenario::paper("pendubot"));
    EventLog log;
    log.add(kick(10, joint, size, duration));
    const Trace t = record(sim, 1.0, &log);
    QCOMPARE(sim.status(), RunStatus::Refused);
    QCOMPARE(t[0].size(), std::size_t{10});  // nothing of the event applied: the run stopped before it
    const QString why = QString::fromStdString(sim.message());
    QVERIFY2(why.contains("@10 kick") && why.contains(says), qPrintable(why));
}

void TestKick::resetClearsAndStateCarriesThePulse()
{
    const Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSimulator(s);
    std::vector<Sample> rows(2);
    for (int k = 0; k < 50; ++k) QVERIFY(sim.step(rows));
    QVERIFY(sim.apply(kick(0, 1, 0.1, 0.05)));  // live: stamped with the next sample, 50
    QCOMPARE(sim.state().kicks.size(), std::size_t{1});
    QCOMPARE(sim.state().kicks[0].end, std::uint64_t{100});
    for (int k = 0; k < 20; ++k) QVERIFY(sim.step(rows));
    // Mid-pulse: a copy of the state continues exactly as the original, the push included.
    const SimulatorState mid = sim.state();
    Simulator copy = makeSimulator(s);
    copy.restore(mid);
    const Trace a = record(sim, 1.0);
    const Trace b = record(copy, 1.0);
    QCOMPARE(firstDifference(a[0], b[0]), a[0].size());
    QVERIFY(sim.state().kicks.empty());  // ended at sample 100
    // Reset forgets a pulse in progress: the run is the un-kicked one.
    QVERIFY(sim.apply(kick(0, 1, 0.1, 0.05)));
    sim.reset();
    QVERIFY(sim.state().kicks.empty());
    Simulator fresh = makeSimulator(s);
    const Trace c = record(sim, 0.5), d = record(fresh, 0.5);
    QCOMPARE(firstDifference(c[0], d[0]), c[0].size());
}

void TestKick::describedForPeople()
{
    const auto pendubot = makePlant("pendubot");
    const auto cart = makePlant("cart-double-pendulum");
    QCOMPARE(describeKick(kick(0, 1, 0.5, 0.05), *pendubot), std::string("kick on joint 2: 0.5 N·m for 0.05 s"));
    QCOMPARE(describeKick(kick(0, 2, -5, 0.05), *cart), std::string("kick on the cart: -5 N for 0.05 s"));
    // x1 of the cart pendulum is the joint between the rods, joint 2.
    QCOMPARE(describeKick(kick(0, 0, 0.1, 0.02), *cart), std::string("kick on joint 2: 0.1 N·m for 0.02 s"));
}

QTEST_APPLESS_MAIN(TestKick)
#include "tst_kick.moc"
