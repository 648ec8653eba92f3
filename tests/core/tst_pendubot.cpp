// SPDX-License-Identifier: MIT
// Pendubot (SPEC §5.1) against the physics and the reference numbers of SPEC §4–§5.
// The test writes SPEC's M, h, G and E itself, so every check compares the plant against an
// independent evaluation of the same equations, never against the plant's own output.
#include "CoreTestTypes.h"
#include "EnergyDrift.h"
#include "Near.h"
#include "plants/Pendubot.h"
#include "sim/PaperCases.h"

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace hsmc::core;

namespace {
constexpr double pi = std::numbers::pi;

struct Reference {
    Eigen::Vector2d f, b;
};

// SPEC §5.1 in the physical coordinates q1 (link 1 from the horizontal), q2 (relative):
//   M q'' + h + G = [u, 0]  =>  f = M^-1 (−h − G), b = M^-1 [1, 0].
Reference referenceDynamics(const Pendubot::Parameters& p, const State& x)
{
    const double q1 = x[0] + pi / 2.0, dq1 = x[1], q2 = x[2], dq2 = x[3];
    Eigen::Matrix2d M;
    M << p.theta1 + p.theta2 + 2.0 * p.theta3 * std::cos(q2), p.theta2 + p.theta3 * std::cos(q2),
        p.theta2 + p.theta3 * std::cos(q2), p.theta2;
    const Eigen::Vector2d h(-p.theta3 * std::sin(q2) * (2.0 * dq1 * dq2 + dq2 * dq2),
                            p.theta3 * std::sin(q2) * dq1 * dq1);
    const Eigen::Vector2d G(p.theta4 * p.g * std::cos(q1) + p.theta5 * p.g * std::cos(q1 + q2),
                            p.theta5 * p.g * std::cos(q1 + q2));
    const auto lu = M.fullPivLu();
    return {lu.solve(-h - G), lu.solve(Eigen::Vector2d(1.0, 0.0))};
}

// SPEC §5.1: E = 1/2 q'^T M q' + t4 g sin q1 + t5 g sin(q1 + q2).
double referenceEnergy(const Pendubot::Parameters& p, const State& x)
{
    const double q1 = x[0] + pi / 2.0, q2 = x[2];
    const Eigen::Vector2d dq(x[1], x[3]);
    Eigen::Matrix2d M;
    M << p.theta1 + p.theta2 + 2.0 * p.theta3 * std::cos(q2), p.theta2 + p.theta3 * std::cos(q2),
        p.theta2 + p.theta3 * std::cos(q2), p.theta2;
    return 0.5 * dq.dot(M * dq) + p.theta4 * p.g * std::sin(q1) + p.theta5 * p.g * std::sin(q1 + q2);
}

State state4(double a, double b, double c, double d)
{
    return State{a, b, c, d, 0.0, 0.0};
}
}  // namespace

class TestPendubot : public QObject {
    Q_OBJECT
private slots:
    void referenceNumbers();
    void paperCase();
    void dynamicsMatchesSpec_data();
    void dynamicsMatchesSpec();
    void equilibria_data();
    void equilibria();
    void derivativeAssemblesEquation1();
    void energyMatchesSpec();
    void energyConserved_data();
    void energyConserved();
    void poseGeometry_data();
    void poseGeometry();
    void parametersAndNames();
};

void TestPendubot::referenceNumbers()
{
    const Pendubot plant;
    // SPEC §5.1: b(0) = (44.872, −85.087), printed to three decimals.
    const Dynamics fb = plant.dynamics(State{});
    HSMC_COMPARE_NEAR(fb.b[0], 44.872, 5e-4);
    HSMC_COMPARE_NEAR(fb.b[1], -85.087, 5e-4);
    QCOMPARE(fb.b[2], 0.0);
    // SPEC §4: c10 = 66.97, c20 = 68.68 (two decimals).
    const SubVec c0 = plant.slopeBounds();
    HSMC_COMPARE_NEAR(c0[0], 66.97, 5e-3);
    HSMC_COMPARE_NEAR(c0[1], 68.68, 5e-3);
    // The paper's slopes lie within their bounds.
    QVERIFY(hsmc::core::paperCase(plant.id()).c[0] < c0[0]);
    QVERIFY(hsmc::core::paperCase(plant.id()).c[1] < c0[1]);
}

void TestPendubot::paperCase()
{
    // SPEC §5.1, the paper's gains and initial state.
    const PaperCase& pc = hsmc::core::paperCase("pendubot");
    QCOMPARE(pc.c[0], 5.807);
    QCOMPARE(pc.c[1], 7.346);
    QCOMPARE(pc.lambda[0], 1.826);
    QCOMPARE(pc.k, 3.687);
    QCOMPARE(pc.eta, 1.427);
    QCOMPARE(pc.dbar[0], 0.2);
    QCOMPARE(pc.dbar[1], 0.2);
    // The seed's X0 = [π/2 + 0.1, 0.1, −0.1, −0.2] is [q1, q1', q2, q2'].
    const State x0 = state4(0.1, 0.1, -0.1, -0.2);
    for (int j = 0; j < kMaxStates; ++j) QCOMPARE(pc.x0[j], x0[j]);
    QCOMPARE(pc.duration, 5.0);
}

void TestPendubot::dynamicsMatchesSpec_data()
{
    QTest::addColumn<State>("x");
    QTest::addColumn<double>("theta3");
    QTest::newRow("upright") << state4(0, 0, 0, 0) << 0.0095;
    QTest::newRow("paper x0") << state4(0.1, 0.1, -0.1, -0.2) << 0.0095;
    QTest::newRow("large angles, fast") << state4(1.3, -4.0, -2.2, 7.5) << 0.0095;
    QTest::newRow("hanging, spinning") << state4(-pi, 3.0, 0.4, -9.0) << 0.0095;
    QTest::newRow("link 2 folded back") << state4(0.7, 2.0, 3.0, 1.0) << 0.0095;
    QTest::newRow("edited theta3") << state4(-0.4, 1.5, 1.1, -2.5) << 0.012;
}

void TestPendubot::dynamicsMatchesSpec()
{
    QFETCH(State, x);
    QFETCH(double, theta3);
    Pendubot::Parameters p;
    p.theta3 = theta3;
    const Pendubot plant(p);
    const Dynamics fb = plant.dynamics(x);
    const Reference ref = referenceDynamics(p, x);
    for (int i = 0; i < 2; ++i) {
        HSMC_COMPARE_NEAR(
            fb.f[i], ref.f(i), 1e-10 * (1.0 + std::abs(ref.f(i))),
            QString("f%1 = %2, SPEC gives %3").arg(i + 1).arg(fb.f[i], 0, 'g', 17).arg(ref.f(i), 0, 'g', 17));
        HSMC_COMPARE_NEAR(
            fb.b[i], ref.b(i), 1e-10 * (1.0 + std::abs(ref.b(i))),
            QString("b%1 = %2, SPEC gives %3").arg(i + 1).arg(fb.b[i], 0, 'g', 17).arg(ref.b(i), 0, 'g', 17));
    }
    QCOMPARE(fb.f[2], 0.0);
}

void TestPendubot::equilibria_data()
{
    // G = 0 when cos q1 = 0 and cos(q1 + q2) = 0: the four rest configurations of a double pendulum.
    QTest::addColumn<State>("x");
    QTest::newRow("up-up (x = 0)") << state4(0, 0, 0, 0);
    QTest::newRow("down-down") << state4(-pi, 0, 0, 0);
    QTest::newRow("up-down") << state4(0, 0, pi, 0);
    QTest::newRow("down-up") << state4(-pi, 0, pi, 0);
}

void TestPendubot::equilibria()
{
    QFETCH(State, x);
    const Dynamics fb = Pendubot().dynamics(x);
    // g·θ/det ~ 1e4 rad/s² per unit of cos: allow the rounding of cos(π/2).
    QVERIFY2(std::abs(fb.f[0]) < 1e-10 && std::abs(fb.f[1]) < 1e-10,
             qPrintable(QString("f = (%1, %2)").arg(fb.f[0]).arg(fb.f[1])));
}

void TestPendubot::derivativeAssemblesEquation1()
{
    // SPEC eq. 1: x'_{2i−1} = x_{2i}, x'_{2i} = f_i + b_i u + d_i.
    const Pendubot plant;
    const State x = state4(0.3, -1.2, 0.8, 2.1);
    const double u = 0.37;
    const SubVec d{0.05, -0.08, 0.0};
    State dx{};
    plant.derivative(x, u, d, dx);
    const Reference ref = referenceDynamics(plant.params(), x);
    QCOMPARE(dx[0], x[1]);
    QCOMPARE(dx[2], x[3]);
    HSMC_COMPARE_NEAR(dx[1], (ref.f(0) + ref.b(0) * u + d[0]), 1e-10);
    HSMC_COMPARE_NEAR(dx[3], (ref.f(1) + ref.b(1) * u + d[1]), 1e-10);
    QCOMPARE(dx[4], 0.0);
    QCOMPARE(dx[5], 0.0);
}

void TestPendubot::energyMatchesSpec()
{
    const Pendubot plant;
    for (const State& x : {state4(0, 0, 0, 0), state4(0.4, -2.0, 1.2, 3.0), state4(-2.5, 5.0, -0.3, -1.0)})
        HSMC_COMPARE_NEAR(plant.energy(x), referenceEnergy(plant.params(), x), 1e-12);
    // Upright at rest: all potential, (θ4 + θ5) g.
    HSMC_COMPARE_NEAR(plant.energy(State{}), (0.2086 + 0.0630) * 9.81, 1e-12);
}

void TestPendubot::energyConserved_data()
{
    QTest::addColumn<State>("x0");
    // Falls from near upright swing through the whole circle, so every term of f is exercised.
    QTest::newRow("falls from near upright") << state4(0.3, 0.0, 0.5, 0.0);
    QTest::newRow("link 1 horizontal, link 2 up") << state4(-pi / 2, 0.0, pi / 2, 0.0);
    QTest::newRow("thrown from hanging") << state4(-pi, 4.0, 0.0, -6.0);
    QTest::newRow("large angles with rates") << state4(1.2, -2.0, -2.0, 3.0);
}

void TestPendubot::energyConserved()
{
    // u = 0, d = 0: the only forces are conservative, so E (SPEC §5.1, evaluated by the test) is
    // constant along the plant's own f. Integrated with odeint's RK4, h = 1e-4 s, over 5 s.
    // E itself can pass through 0 (its zero is the pivot's height), so the drift is measured
    // against (θ4 + θ5) g, the potential energy of the upright at rest — the size of the
    // energy exchanged between the links during a swing.
    QFETCH(State, x0);
    const Pendubot plant;
    const auto& p = plant.params();
    const double scale = (p.theta4 + p.theta5) * p.g;
    State x = x0;
    const double worst = hsmc::test::worstEnergyDrift(
        plant, [&](const State& s) { return referenceEnergy(p, s); }, x, 1e-4, 50000, 100, scale);
    QVERIFY2(worst < 1e-9, qPrintable(QString("relative energy drift %1").arg(worst)));
    // The plant really moved: the test is not passing on a state at rest.
    QVERIFY(std::abs(x[0] - x0[0]) + std::abs(x[2] - x0[2]) > 0.1);
}

void TestPendubot::poseGeometry_data()
{
    QTest::addColumn<State>("x");
    QTest::addColumn<double>("joint_x");
    QTest::addColumn<double>("joint_y");
    QTest::addColumn<double>("tip_x");
    QTest::addColumn<double>("tip_y");
    const Pendubot plant;
    const double l1 = plant.link1(), l2 = plant.link2();
    // Upright: the tip at height l1 + l2 right above the pivot.
    QTest::newRow("upright") << state4(0, 0, 0, 0) << 0.0 << l1 << 0.0 << l1 + l2;
    // q1 = 0: link 1 horizontal towards +x; q2 = π/2: link 2 straight up from the elbow.
    QTest::newRow("horizontal then up") << state4(-pi / 2, 0, pi / 2, 0) << l1 << 0.0 << l1 << l2;
    // Hanging straight down.
    QTest::newRow("hanging") << state4(-pi, 0, 0, 0) << 0.0 << -l1 << 0.0 << -(l1 + l2);
    // Link 1 up, link 2 folded down onto it: the tip is l1 − l2 above the pivot.
    QTest::newRow("folded") << state4(0, 0, pi, 0) << 0.0 << l1 << 0.0 << l1 - l2;
}

void TestPendubot::poseGeometry()
{
    QFETCH(State, x);
    QFETCH(double, joint_x);
    QFETCH(double, joint_y);
    QFETCH(double, tip_x);
    QFETCH(double, tip_y);
    const Pendubot plant;
    const PlantPose pose = plant.pose(x);
    QVERIFY(!pose.onCart);
    QCOMPARE(pose.chainSize, 3);
    const double tol = 1e-12;
    QVERIFY(std::abs(pose.chain[0].x) < tol && std::abs(pose.chain[0].y) < tol);
    QVERIFY(std::abs(pose.chain[1].x - joint_x) < tol && std::abs(pose.chain[1].y - joint_y) < tol);
    QVERIFY(std::abs(pose.chain[2].x - tip_x) < tol && std::abs(pose.chain[2].y - tip_y) < tol);
    HSMC_COMPARE_NEAR(plant.reach(), (plant.link1() + plant.link2()), tol);
    // l1 = θ3/θ5 exactly (θ3 = m2 l1 lc2, θ5 = m2 lc2); l2 = 2 lc2 for a uniform link 2.
    HSMC_COMPARE_NEAR(plant.link1(), 0.0095 / 0.0630, tol);
}

void TestPendubot::parametersAndNames()
{
    const Pendubot plant;
    QCOMPARE(plant.id(), std::string_view("pendubot"));
    QCOMPARE(plant.subsystems(), 2);
    QCOMPARE(plant.states(), 4);
    const auto params = plant.parameters();
    const char* names[] = {"theta1", "theta2", "theta3", "theta4", "theta5", "g"};
    const double values[] = {0.0308, 0.0106, 0.0095, 0.2086, 0.0630, 9.81};
    QCOMPARE(params.size(), std::size_t(6));
    for (std::size_t i = 0; i < params.size(); ++i) {
        QCOMPARE(params[i].name, std::string(names[i]));
        QCOMPARE(params[i].value, values[i]);
    }
    for (int j = 0; j < 4; ++j) {
        QVERIFY(!plant.stateName(j).empty());
        QCOMPARE(plant.stateUnit(j), std::string(j % 2 == 0 ? "rad" : "rad/s"));
    }
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)plant.stateName(4));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)plant.stateUnit(-1));
    QCOMPARE(plant.inputUnit(), std::string_view("N·m"));
    QCOMPARE(plant.inputName(), std::string_view("torque on joint 1"));
}

QTEST_APPLESS_MAIN(TestPendubot)
#include "tst_pendubot.moc"
