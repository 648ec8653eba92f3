// SPDX-License-Identifier: MIT
// The rotary (Furuta) pendulum (plants/FurutaPendulum) against physics worked out here, not the
// plant's expressions: its Lagrangian written from the 3-D kinematics of each point of the arm
// and of the pendulum (Euler–Lagrange by finite differences, LagrangeCheck.h), energy
// conservation, hand-computed slope bounds, the pose in space, the closed loop of the lab's
// default case under both controllers with the disturbance on, and the factory's overrides.
// Convention (Help ▸ Rotary pendulum): x = [al, al', th, th'], al the pendulum from upright
// (positive when its tip moves the way th increases), th the arm about the vertical axis.
#include "CoreTestTypes.h"
#include "EnergyDrift.h"
#include "LagrangeCheck.h"
#include "Near.h"
#include "plants/FurutaPendulum.h"
#include "plants/PlantRegistry.h"
#include "sim/PaperCases.h"
#include "sim/Scenario.h"

#include <Eigen/Dense>

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace hsmc::core;
using Params = FurutaPendulum::Parameters;
using hsmc::test::Vec;
Q_DECLARE_METATYPE(Params)

namespace {
constexpr double pi = std::numbers::pi;

// L = T − V from the kinematics, q = (al, th). With the arm's direction e_r = (cos th, sin th, 0)
// and e_t = (−sin th, cos th, 0) (so e_r' = th' e_t, e_t' = −th' e_r):
//   arm point at s ∈ [0, L1]:       r = s e_r,                           v = s th' e_t;
//   pendulum point at s ∈ [0, L2]:  r = L1 e_r + s (sin al e_t + cos al z),
//                                   v = L1 th' e_t + s cos al al' e_t − s sin al th' e_r − s sin al al' z.
double lagrangian(const Params& p, const Vec<2>& q, const Vec<2>& w)
{
    const double al = q(0), th = q(1), dal = w(0), dth = w(1);
    const Eigen::Vector3d er(std::cos(th), std::sin(th), 0), et(-std::sin(th), std::cos(th), 0), z(0, 0, 1);
    const double rho1 = p.m1 / p.L1, rho2 = p.m2 / p.L2;
    const double Tarm = hsmc::test::alongRod(p.L1, [&](double s) { return 0.5 * rho1 * (s * dth * et).squaredNorm(); });
    const double Tpen = hsmc::test::alongRod(p.L2, [&](double s) {
        const Eigen::Vector3d v =
            p.L1 * dth * et + s * std::cos(al) * dal * et - s * std::sin(al) * dth * er - s * std::sin(al) * dal * z;
        return 0.5 * rho2 * v.squaredNorm();
    });
    const double V = hsmc::test::alongRod(p.L2, [&](double s) { return rho2 * p.g * s * std::cos(al); });
    return Tarm + Tpen - V;
}
double energyFromKinematics(const Params& p, const State& x)
{
    const Vec<2> q(x[0], x[2]);
    return lagrangian(p, q, Vec<2>(x[1], x[3])) - 2 * lagrangian(p, q, Vec<2>::Zero());
}
// [al'', th''] under the motor torque tau (a generalised force along th only).
Vec<2> lagrangeAcceleration(const Params& p, const State& x, double tau)
{
    return hsmc::test::eulerLagrangeAcceleration<2>(
        [&](const Vec<2>& q, const Vec<2>& v) { return lagrangian(p, q, v); }, Vec<2>(x[0], x[2]), Vec<2>(x[1], x[3]),
        Vec<2>(0.0, tau));
}

Params edited()
{
    Params p;
    p.m1 = 0.2;
    p.L1 = 0.15;
    p.m2 = 0.05;
    p.L2 = 0.3;
    return p;
}
}  // namespace

class TestFuruta : public QObject {
    Q_OBJECT
private slots:
    void dynamicsMatchLagrangian_data();
    void dynamicsMatchLagrangian();
    void massMatrixIsTheKineticEnergy();
    void energyConserved_data();
    void energyConserved();
    void slopeBoundsByHand();
    void lawTurnsSingularWhereTheHelpSays();
    void defaultCaseSettles_data();
    void defaultCaseSettles();
    void poseInSpace();
    void namesAndUnits();
    void overridesAndRefusals();
};

void TestFuruta::dynamicsMatchLagrangian_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<int>("seed");
    QTest::newRow("QUBE-Servo 2") << Params{} << 1;
    QTest::newRow("edited") << edited() << 2;
}

void TestFuruta::dynamicsMatchLagrangian()
{
    // f + b u at random states (any angles, fast rates) and torques against the Euler–Lagrange
    // accelerations; tolerance 1e-6 relative (the differences' O(hq²) error is ≈ 1e-8).
    QFETCH(Params, p);
    QFETCH(int, seed);
    const FurutaPendulum plant(p);
    std::mt19937 gen(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> angle(-pi, pi), rate(-15.0, 15.0), torque(-0.2, 0.2);
    for (int n = 0; n < 50; ++n) {
        const State x{angle(gen), rate(gen), angle(gen), rate(gen)};
        const double u = torque(gen);
        const Dynamics fb = plant.dynamics(x);
        const Vec<2> ref = lagrangeAcceleration(p, x, u);
        for (int i = 0; i < 2; ++i)
            HSMC_COMPARE_NEAR(fb.f[i] + fb.b[i] * u, ref(i), 1e-6 * (1 + std::abs(ref(i))),
                              QString("state %1, x'%2").arg(n).arg(2 * i + 2));
        const Vec<2> ref0 = lagrangeAcceleration(p, x, 0.0), ref1 = lagrangeAcceleration(p, x, 1e-3);
        for (int i = 0; i < 2; ++i)
            HSMC_COMPARE_NEAR(fb.b[i], (ref1(i) - ref0(i)) / 1e-3, 1e-6 * (1 + std::abs(fb.b[i])));
    }
    // At the upright, by hand (QUBE-Servo 2): Jp = m2 L2²/3 = 1.33128e-4, Jr = m1 L1²/3 + m2 L1² =
    // 4.021917e-4, K = m2 L1 L2/2 = 1.3158e-4 kg·m², Δ = Jp Jr − K² = 3.622968e-8;
    // b(0) = (−K, Jp)/Δ = (−3631.83, 3674.56) rad/s² per N·m.
    if (QTest::currentDataTag() == QByteArray("QUBE-Servo 2")) {
        const Dynamics fb0 = plant.dynamics(State{});
        HSMC_COMPARE_NEAR(fb0.b[0], -3631.83, 0.01);
        HSMC_COMPARE_NEAR(fb0.b[1], 3674.56, 0.01);
    }
}

void TestFuruta::massMatrixIsTheKineticEnergy()
{
    const Params p = edited();
    const FurutaPendulum plant(p);
    const State x{0.9, -3.0, 1.2, 2.5};
    const auto mm = plant.massMatrix(x);
    const double T = 0.5 * (mm[0] * x[1] * x[1] + 2 * mm[1] * x[1] * x[3] + mm[3] * x[3] * x[3]);
    const Vec<2> q(x[0], x[2]);
    const double Tref = lagrangian(p, q, Vec<2>(x[1], x[3])) - lagrangian(p, q, Vec<2>::Zero());
    HSMC_COMPARE_NEAR(T, Tref, 1e-14);
    QCOMPARE(mm[1], mm[2]);
    HSMC_COMPARE_NEAR(plant.energy(x), energyFromKinematics(p, x), 1e-14);
}

void TestFuruta::energyConserved_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<State>("x0");
    QTest::newRow("falls from near upright") << Params{} << State{0.2, 0, 0, 0};
    QTest::newRow("arm spinning, pendulum swinging") << Params{} << State{pi / 2, 5.0, 0, 10.0};
    QTest::newRow("edited, thrown") << edited() << State{-1.0, -8.0, 0.5, 4.0};
}

void TestFuruta::energyConserved()
{
    // u = 0, d = 0: T + V of the kinematics stays constant. RK4 over 5 s with h = 1e-4 s, against
    // G = m2 g L2/2, the upright pendulum's potential energy. RK4's own error stays below 1e-11
    // of it (measured 3e-13 … 1.1e-12); the bound 1e-10 leaves room, and a wrong term (a Coriolis
    // factor 1 for 2) drifts by 7e-2 or more.
    QFETCH(Params, p);
    QFETCH(State, x0);
    const FurutaPendulum plant(p);
    State x = x0;
    const double worst = hsmc::test::worstEnergyDrift(
        plant, [&](const State& s) { return energyFromKinematics(p, s); }, x, 1e-4, 50000, 100, p.m2 * p.g * p.L2 / 2);
    QVERIFY2(worst < 1e-10, qPrintable(QString("relative energy drift %1").arg(worst)));
    QVERIFY(std::abs(x[0] - x0[0]) + std::abs(x[1] - x0[1]) > 0.1);
}

void TestFuruta::slopeBoundsByHand()
{
    // c_i0 = |∂f_i/∂x1| at the upright. By hand (QUBE-Servo 2; Jp, Jr, K, Δ as above,
    // G = m2 g L2/2 = 0.01518588 N·m): c10 = Jr G/Δ = 168.581, c20 = K G/Δ = 55.1525.
    const SubVec c0 = FurutaPendulum().slopeBounds();
    HSMC_COMPARE_NEAR(c0[0], 168.581, 1e-3);
    HSMC_COMPARE_NEAR(c0[1], 55.1525, 1e-4);
    for (const Params& p : {Params{}, edited()}) {
        const double h = 1e-4;
        const Vec<2> up = lagrangeAcceleration(p, State{h, 0, 0, 0}, 0.0);
        const Vec<2> down = lagrangeAcceleration(p, State{-h, 0, 0, 0}, 0.0);
        const SubVec got = FurutaPendulum(p).slopeBounds();
        for (int i = 0; i < 2; ++i) {
            const double ref = std::abs((up(i) - down(i)) / (2 * h));
            HSMC_COMPARE_NEAR(got[i], ref, 1e-6 * ref);
        }
    }
    const PaperCase& pc = paperCase("furuta-pendulum");
    for (int i = 0; i < 2; ++i) QVERIFY(pc.c[i] > 0 && pc.c[i] < c0[i]);
}

void TestFuruta::lawTurnsSingularWhereTheHelpSays()
{
    // Σ α_i b_i(α) = λ1 b1 + b2 ∝ Jp − λ1 K cos α: with the default λ1 = 1.2 it is zero at
    // cos α = Jp/(1.2 K) = 1.33128/(1.2 · 1.3158) = 0.843138, α = 0.5677 rad (Help ▸ Rotary
    // pendulum), negative inside, positive outside; at the upright 1.2 · (−3631.83) + 3674.56.
    const FurutaPendulum plant;
    const double lambda1 = paperCase("furuta-pendulum").lambda[0];
    QCOMPARE(lambda1, 1.2);
    const auto den = [&](double al) {
        const Dynamics fb = plant.dynamics(State{al, 0, 0, 0});
        return lambda1 * fb.b[0] + fb.b[1];
    };
    HSMC_COMPARE_NEAR(den(0.0), -683.64, 0.01);
    QVERIFY(den(0.5677 - 1e-3) < 0 && den(0.5677 + 1e-3) > 0);
    QVERIFY(den(-0.5677 + 1e-3) < 0 && den(-0.5677 - 1e-3) > 0);
}

void TestFuruta::defaultCaseSettles_data()
{
    QTest::addColumn<QString>("controller");
    QTest::newRow("hrsmc") << "hrsmc";
    QTest::newRow("hrfsmc") << "hrfsmc";
}

void TestFuruta::defaultCaseSettles()
{
    // The lab's default case (pendulum 0.15 rad off, disturbance ±0.1 on both subsystems): the
    // run reaches its end, the pendulum never leaves ±π/2, and from 2 s on the pendulum is within
    // 0.01 rad of upright and the arm within 0.01 rad of where it started.
    QFETCH(QString, controller);
    const Scenario s = Scenario::paper("furuta-pendulum");
    QVERIFY(s.sim.disturbance && s.sim.amplitude == 0.1);
    QCOMPARE(s.x0[0], 0.15);
    Simulator sim = makeSingle(s, *findLane(s, controller.toStdString()));
    double peak = 0, late = 0, lastT = -1;
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        const State& x = rows[0].x;
        lastT = rows[0].t;
        peak = std::max(peak, std::abs(x[0]));
        if (rows[0].t >= 2.0) late = std::max({late, std::abs(x[0]), std::abs(x[2])});
    });
    QVERIFY2(sim.status() == RunStatus::Running, sim.message().c_str());
    QVERIFY(std::abs(lastT - s.duration) < 1e-9);  // the row at t = duration was published
    QVERIFY2(peak < pi / 2, qPrintable(QString::number(peak)));
    QVERIFY2(late < 0.01, qPrintable(QString("late |x| %1").arg(late)));
}

void TestFuruta::poseInSpace()
{
    const Params p;
    const FurutaPendulum plant(p);
    // Upright, arm along +x: motor axis (0, 0, 0), arm tip (L1, 0, 0), pendulum tip (L1, 0, L2).
    PlantPose pose = plant.pose(State{});
    QVERIFY(pose.spatial && !pose.onCart);
    QCOMPARE(pose.chainSize, 3);
    HSMC_COMPARE_NEAR(pose.chain3[1].x, p.L1, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain3[2].x, p.L1, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain3[2].z, p.L2, 1e-15);
    // Arm along +y (th = π/2), pendulum horizontal (al = π/2): it leans the way th increases,
    // e_t = (−1, 0, 0), so its tip is at (−L2, L1, 0).
    pose = plant.pose(State{pi / 2, 0, pi / 2, 0});
    HSMC_COMPARE_NEAR(pose.chain3[1].x, 0.0, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain3[1].y, p.L1, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain3[2].x, -p.L2, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain3[2].y, p.L1, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain3[2].z, 0.0, 1e-15);
    // Every link keeps its length, and the side view is (y, z): seen along the arm at rest.
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> angle(-pi, pi);
    for (int n = 0; n < 20; ++n) {
        pose = plant.pose(State{angle(gen), 0, angle(gen), 0});
        const auto len = [&](int a, int b) {
            const auto& A = pose.chain3[a];
            const auto& B = pose.chain3[b];
            return std::hypot(A.x - B.x, A.y - B.y, A.z - B.z);
        };
        HSMC_COMPARE_NEAR(len(0, 1), p.L1, 1e-15);
        HSMC_COMPARE_NEAR(len(1, 2), p.L2, 1e-15);
        HSMC_COMPARE_NEAR(pose.chain3[1].z, 0.0, 1e-15);  // the arm turns in the horizontal plane
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(pose.chain[k].x, pose.chain3[k].y);
            QCOMPARE(pose.chain[k].y, pose.chain3[k].z);
        }
    }
    HSMC_COMPARE_NEAR(plant.reach(), p.L1 + p.L2, 1e-15);
}

void TestFuruta::namesAndUnits()
{
    const FurutaPendulum plant;
    QCOMPARE(plant.id(), std::string_view("furuta-pendulum"));
    QCOMPARE(plant.subsystems(), 2);
    QCOMPARE(plant.inputUnit(), std::string_view("N·m"));
    QCOMPARE(plant.stateUnit(2), std::string("rad"));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)plant.stateName(4));
    // Only the pendulum can fall; the arm turns freely.
    QCOMPARE(plant.envelope().size(), std::size_t(1));
    QCOMPARE(plant.envelope()[0].weights[0], 1.0);
    QCOMPARE(plant.inputDirection()[1], 1.0);
}

void TestFuruta::overridesAndRefusals()
{
    const auto plant = makePlant("furuta-pendulum", {{"L2", 0.2}, {"m2", 0.03}});
    const auto params = plant->parameters();
    QCOMPARE(params.size(), std::size_t(5));
    QCOMPARE(params[3].name, std::string("L2"));
    QCOMPARE(params[3].value, 0.2);
    QCOMPARE(params[2].value, 0.03);
    HSMC_COMPARE_NEAR(plant->reach(), 0.285, 1e-15);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("furuta-pendulum", {{"m1", -0.1}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("furuta-pendulum", {{"L1", 0.0}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("furuta-pendulum", {{"g", INFINITY}}));
    try {
        (void)makePlant("furuta-pendulum", {{"l1", 0.1}});
        QFAIL("an unknown parameter was accepted");
    } catch (const std::invalid_argument& e) {
        QVERIFY(QString(e.what()).contains("l1") && QString(e.what()).contains("furuta-pendulum"));
    }
}

QTEST_APPLESS_MAIN(TestFuruta)
#include "tst_furuta.moc"
