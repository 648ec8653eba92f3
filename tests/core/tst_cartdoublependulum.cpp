// SPDX-License-Identifier: MIT
// Cart double inverted pendulum (SPEC §5.2) against SPEC's mass matrix, energy and reference
// numbers. The test builds Mass·[th1'', th2'', x''] = rhs itself, solves it with Eigen and maps
// the result to the controller coordinates x1 = th2 − th1, x3 = th1, x5 = x (SPEC §5.2).
#include "CoreTestTypes.h"
#include "EnergyDrift.h"
#include "Near.h"
#include "plants/CartDoublePendulum.h"
#include "sim/PaperCases.h"

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace hsmc::core;
using Params = CartDoublePendulum::Parameters;
Q_DECLARE_METATYPE(Params)

namespace {
constexpr double pi = std::numbers::pi;

// SPEC §5.2's lumped constants (C with m2·l1², the Lagrangian value).
struct Lumped {
    double A, B, C, D2, E, F;
};
Lumped lumped(const Params& p)
{
    return {p.cartMass + p.m1 + p.m2, p.m1 * p.l1 / 2 + p.m2 * p.l1, p.m1 * p.l1 * p.l1 / 3 + p.m2 * p.l1 * p.l1,
            p.m2 * p.l2 / 2,          p.m2 * p.l1 * p.l2 / 2,        p.m2 * p.l2 * p.l2 / 3};
}

struct Phys {
    double th1, th2, xc, dth1, dth2, dxc;
};
// Controller coordinates → physical, written from SPEC §5.2 (not from the plant's helper).
Phys physical(const State& x)
{
    return {x[2], x[0] + x[2], x[4], x[3], x[1] + x[3], x[5]};
}

Dynamics referenceDynamics(const Params& p, const State& x)
{
    const auto [A, B, C, D2, E, F] = lumped(p);
    const Phys q = physical(x);
    Eigen::Matrix3d mass;
    mass << C, E * std::cos(q.th1 - q.th2), B * std::cos(q.th1), E * std::cos(q.th1 - q.th2), F, D2 * std::cos(q.th2),
        B * std::cos(q.th1), D2 * std::cos(q.th2), A;
    const Eigen::Vector3d rhs0(-E * std::sin(q.th1 - q.th2) * q.dth2 * q.dth2 + B * p.g * std::sin(q.th1),
                               E * std::sin(q.th1 - q.th2) * q.dth1 * q.dth1 + D2 * p.g * std::sin(q.th2),
                               B * std::sin(q.th1) * q.dth1 * q.dth1 + D2 * std::sin(q.th2) * q.dth2 * q.dth2);
    const auto ldlt = mass.ldlt();  // Mass is symmetric positive definite (a kinetic energy)
    const Eigen::Vector3d acc0 = ldlt.solve(rhs0);
    const Eigen::Vector3d accU = ldlt.solve(Eigen::Vector3d(0, 0, 1));  // rhs per unit force u
    Dynamics d;
    d.f = {acc0(1) - acc0(0), acc0(0), acc0(2)};
    d.b = {accU(1) - accU(0), accU(0), accU(2)};
    return d;
}

double referenceEnergy(const Params& p, const State& x)
{
    const auto [A, B, C, D2, E, F] = lumped(p);
    const Phys q = physical(x);
    return 0.5 * A * q.dxc * q.dxc + B * std::cos(q.th1) * q.dxc * q.dth1 + D2 * std::cos(q.th2) * q.dxc * q.dth2 +
           0.5 * C * q.dth1 * q.dth1 + E * std::cos(q.th1 - q.th2) * q.dth1 * q.dth2 + 0.5 * F * q.dth2 * q.dth2 +
           B * p.g * std::cos(q.th1) + D2 * p.g * std::cos(q.th2);
}

// SPEC §4's printed closed forms (with the paper's C = m1 l1²/3 + m2 l2²).
SubVec referenceBounds(const Params& p, double c30Divisor = 2.0)
{
    const double M = p.cartMass, m1 = p.m1, m2 = p.m2, l1 = p.l1, l2 = p.l2, g = p.g;
    const double A = M + m1 + m2, B = m1 * l1 / 2 + m2 * l1, C = m1 * l1 * l1 / 3 + m2 * l2 * l2;
    const double den = (m2 / 4 - A / 3) * (B * B - A * C) - m2 * (B - A * l1) * (B - A * l1) / 4;
    return {g * std::abs(A * A * (B / 3 - m2 * l2 / 4) / den), g * std::abs(A * A * (C - B * l1) / (2 * l2 * den)),
            g * std::abs((A * B * (B / 3 - m2 * l1 / 4) + A * (C * m2 - B * m2 * l1) / c30Divisor) / den)};
}

Params edited()
{
    Params p;
    p.cartMass = 2.5;
    p.m1 = 0.7;
    p.m2 = 0.4;
    p.l1 = 0.3;
    p.l2 = 0.15;
    return p;
}
}  // namespace

class TestCartDoublePendulum : public QObject {
    Q_OBJECT
private slots:
    void referenceNumbers();
    void slopeBoundsFollowSpec_data();
    void slopeBoundsFollowSpec();
    void paperCase();
    void dynamicsMatchesSpec_data();
    void dynamicsMatchesSpec();
    void equilibria_data();
    void equilibria();
    void energyMatchesSpec();
    void energyConserved_data();
    void energyConserved();
    void coordinateRoundTrip_data();
    void coordinateRoundTrip();
    void poseGeometry_data();
    void poseGeometry();
    void namesAndUnits();
};

void TestCartDoublePendulum::referenceNumbers()
{
    const CartDoublePendulum plant;
    // SPEC §5.2: b(0) = (13.333, −10.000, 0.778) in controller coordinates.
    const Dynamics fb = plant.dynamics(State{});
    const double expected[] = {13.333, -10.000, 0.778};
    for (int i = 0; i < 3; ++i)
        HSMC_COMPARE_NEAR(fb.b[i], expected[i], 5e-4, QString("b%1 = %2").arg(i + 1).arg(fb.b[i], 0, 'g', 10));
    // SPEC §4: c_i0 = (294.30, 98.10, 11.445).
    const SubVec c0 = plant.slopeBounds();
    HSMC_COMPARE_NEAR(c0[0], 294.30, 5e-3);
    HSMC_COMPARE_NEAR(c0[1], 98.10, 5e-3);
    HSMC_COMPARE_NEAR(c0[2], 11.445, 5e-4);
    // SPEC's note: with c30's last "/2" read as "/4" the bound would be 13.08.
    HSMC_COMPARE_NEAR(referenceBounds(plant.params(), 4.0)[2], 13.08, 5e-3);
    for (int i = 0; i < 3; ++i) QVERIFY(hsmc::core::paperCase(plant.id()).c[i] < c0[i]);
}

void TestCartDoublePendulum::slopeBoundsFollowSpec_data()
{
    QTest::addColumn<Params>("p");
    QTest::newRow("paper") << Params{};
    QTest::newRow("edited masses and lengths") << edited();
}

void TestCartDoublePendulum::slopeBoundsFollowSpec()
{
    QFETCH(Params, p);
    const SubVec c0 = CartDoublePendulum(p).slopeBounds();
    const SubVec ref = referenceBounds(p);
    for (int i = 0; i < 3; ++i) HSMC_COMPARE_NEAR(c0[i], ref[i], 1e-12 * ref[i]);
}

void TestCartDoublePendulum::paperCase()
{
    const PaperCase& pc = hsmc::core::paperCase("cart-double-pendulum");
    const double c[] = {7.317, 3.876, 1.956};
    for (int i = 0; i < 3; ++i) {
        QCOMPARE(pc.c[i], c[i]);
        QCOMPARE(pc.dbar[i], 0.2);
    }
    QCOMPARE(pc.lambda[0], 0.819);
    QCOMPARE(pc.lambda[1], 0.317);
    QCOMPARE(pc.k, 3.502);
    QCOMPARE(pc.eta, 8.691);
    const State x0{-0.1, 0, 0.1, 0, 0.1, 0};
    for (int j = 0; j < 6; ++j) QCOMPARE(pc.x0[j], x0[j]);
    QCOMPARE(pc.duration, 6.0);
}

void TestCartDoublePendulum::dynamicsMatchesSpec_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<State>("x");
    QTest::newRow("upright") << Params{} << State{};
    QTest::newRow("paper x0") << Params{} << State{-0.1, 0, 0.1, 0, 0.1, 0};
    QTest::newRow("large angles, fast") << Params{} << State{1.4, -6.0, -0.9, 8.0, 0.3, -2.0};
    QTest::newRow("rods hanging") << Params{} << State{0.2, 1.0, pi - 0.1, -3.0, -1.0, 0.5};
    QTest::newRow("edited, l1 != l2") << edited() << State{0.5, 2.0, -0.7, -1.5, 0.2, 1.0};
}

void TestCartDoublePendulum::dynamicsMatchesSpec()
{
    QFETCH(Params, p);
    QFETCH(State, x);
    const Dynamics fb = CartDoublePendulum(p).dynamics(x);
    const Dynamics ref = referenceDynamics(p, x);
    for (int i = 0; i < 3; ++i) {
        HSMC_COMPARE_NEAR(
            fb.f[i], ref.f[i], 1e-10 * (1 + std::abs(ref.f[i])),
            QString("f%1 = %2, SPEC gives %3").arg(i + 1).arg(fb.f[i], 0, 'g', 17).arg(ref.f[i], 0, 'g', 17));
        HSMC_COMPARE_NEAR(
            fb.b[i], ref.b[i], 1e-10 * (1 + std::abs(ref.b[i])),
            QString("b%1 = %2, SPEC gives %3").arg(i + 1).arg(fb.b[i], 0, 'g', 17).arg(ref.b[i], 0, 'g', 17));
    }
}

void TestCartDoublePendulum::equilibria_data()
{
    // Rest with both rods vertical is an equilibrium wherever the cart is (translation invariance).
    QTest::addColumn<State>("x");
    QTest::newRow("upright (x = 0)") << State{};
    QTest::newRow("upright, cart displaced") << State{0, 0, 0, 0, 0.7, 0};
    QTest::newRow("both rods down") << State{0, 0, pi, 0, 0, 0};
    QTest::newRow("lower down, upper up") << State{-pi, 0, pi, 0, 0, 0};
}

void TestCartDoublePendulum::equilibria()
{
    QFETCH(State, x);
    const Dynamics fb = CartDoublePendulum().dynamics(x);
    for (int i = 0; i < 3; ++i) HSMC_COMPARE_NEAR(fb.f[i], 0.0, 1e-10, QString("f%1 = %2").arg(i + 1).arg(fb.f[i]));
}

void TestCartDoublePendulum::energyMatchesSpec()
{
    const CartDoublePendulum plant;
    const State x{0.3, -1.0, 0.4, 2.0, 0.1, -0.5};
    HSMC_COMPARE_NEAR(plant.energy(x), referenceEnergy(plant.params(), x), 1e-12);
    // Upright at rest: (B + D2) g = (0.15 + 0.05)·9.81 J.
    HSMC_COMPARE_NEAR(plant.energy(State{}), 0.2 * 9.81, 1e-12);
}

void TestCartDoublePendulum::energyConserved_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<State>("x0");
    QTest::newRow("falls from near upright") << Params{} << State{0.4, 0, 0.3, 0, 0, 0};
    QTest::newRow("rods horizontal, cart moving") << Params{} << State{0, 0, pi / 2, 0, 0, 0.5};
    QTest::newRow("thrown, large rates") << Params{} << State{1.0, -5.0, -0.5, 4.0, 0, 1.0};
    QTest::newRow("edited, l1 != l2") << edited() << State{0.8, 0, 0.6, 1.0, 0, 0};
}

void TestCartDoublePendulum::energyConserved()
{
    // u = 0, d = 0: E_tot (SPEC §5.2, evaluated by the test) is constant along the plant's f.
    // RK4 over 5 s with h = 5e-5 s: the 0.1 m rods swing at tens of rad/s, and with h = 1e-4 s
    // RK4's own error (≈ 8e-10 here) would sit just under the bound. E_tot's zero is arbitrary
    // (the cart's height), so the drift is measured against (B + D2) g, the potential energy of
    // the upright rods at rest.
    QFETCH(Params, p);
    QFETCH(State, x0);
    const CartDoublePendulum plant(p);
    const auto L = lumped(p);
    const double scale = (L.B + L.D2) * p.g;
    State x = x0;
    const double worst = hsmc::test::worstEnergyDrift(
        plant, [&](const State& s) { return referenceEnergy(p, s); }, x, 5e-5, 100000, 200, scale);
    QVERIFY2(worst < 1e-9, qPrintable(QString("relative energy drift %1").arg(worst)));
    QVERIFY(std::abs(x[2] - x0[2]) > 0.1);
}

void TestCartDoublePendulum::coordinateRoundTrip_data()
{
    QTest::addColumn<State>("x");
    QTest::newRow("zero") << State{};
    QTest::newRow("paper x0") << State{-0.1, 0, 0.1, 0, 0.1, 0};
    QTest::newRow("all entries") << State{0.25, -1.5, -0.75, 2.25, 3.5, -0.125};
}

void TestCartDoublePendulum::coordinateRoundTrip()
{
    QFETCH(State, x);
    const auto q = CartDoublePendulum::toPhysical(x);
    // SPEC §5.2: x1 = th2 − th1, x3 = th1, x5 = x (the chosen values are exact in binary).
    QCOMPARE(q.th1, x[2]);
    QCOMPARE(q.th2, x[0] + x[2]);
    QCOMPARE(q.xc, x[4]);
    QCOMPARE(q.dth1, x[3]);
    QCOMPARE(q.dth2, x[1] + x[3]);
    QCOMPARE(q.dxc, x[5]);
    const State back = CartDoublePendulum::fromPhysical(q);
    for (int j = 0; j < 6; ++j) QCOMPARE(back[j], x[j]);
}

void TestCartDoublePendulum::poseGeometry_data()
{
    QTest::addColumn<State>("x");
    QTest::addColumn<double>("joint_x");
    QTest::addColumn<double>("joint_y");
    QTest::addColumn<double>("tip_x");
    QTest::addColumn<double>("tip_y");
    const double l = 0.1;
    QTest::newRow("upright") << State{} << 0.0 << l << 0.0 << 2 * l;
    QTest::newRow("upright, cart at 0.5") << State{0, 0, 0, 0, 0.5, 0} << 0.5 << l << 0.5 << 2 * l;
    // th1 = π/2: the lower rod lies towards +x (positive angles move the tips towards +x);
    // x1 = −π/2 makes th2 = 0: the upper rod points up from the elbow.
    QTest::newRow("lower horizontal, upper up") << State{-pi / 2, 0, pi / 2, 0, 0, 0} << l << 0.0 << l << l;
    // th1 = 0, th2 = −π/2: upper rod towards −x.
    QTest::newRow("upper horizontal left") << State{-pi / 2, 0, 0, 0, 0, 0} << 0.0 << l << -l << l;
}

void TestCartDoublePendulum::poseGeometry()
{
    QFETCH(State, x);
    QFETCH(double, joint_x);
    QFETCH(double, joint_y);
    QFETCH(double, tip_x);
    QFETCH(double, tip_y);
    const CartDoublePendulum plant;
    const PlantPose pose = plant.pose(x);
    QVERIFY(pose.onCart);
    QCOMPARE(pose.chainSize, 3);
    const double tol = 1e-12;
    QVERIFY(std::abs(pose.chain[0].x - x[4]) < tol && std::abs(pose.chain[0].y) < tol);
    QVERIFY(std::abs(pose.chain[1].x - joint_x) < tol && std::abs(pose.chain[1].y - joint_y) < tol);
    QVERIFY(std::abs(pose.chain[2].x - tip_x) < tol && std::abs(pose.chain[2].y - tip_y) < tol);
    HSMC_COMPARE_NEAR(plant.reach(), 0.2, tol);
}

void TestCartDoublePendulum::namesAndUnits()
{
    const CartDoublePendulum plant;
    QCOMPARE(plant.id(), std::string_view("cart-double-pendulum"));
    QCOMPARE(plant.subsystems(), 3);
    const char* units[] = {"rad", "rad/s", "rad", "rad/s", "m", "m/s"};
    for (int j = 0; j < 6; ++j) QCOMPARE(plant.stateUnit(j), std::string(units[j]));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)plant.stateName(6));
    QCOMPARE(plant.inputUnit(), std::string_view("N"));
    QCOMPARE(plant.inputName(), std::string_view("force on the cart"));
    const auto params = plant.parameters();
    const char* names[] = {"M", "m1", "m2", "l1", "l2", "g"};
    QCOMPARE(params.size(), std::size_t(6));
    for (std::size_t i = 0; i < 6; ++i) QCOMPARE(params[i].name, std::string(names[i]));
}

QTEST_APPLESS_MAIN(TestCartDoublePendulum)
#include "tst_cartdoublependulum.moc"
