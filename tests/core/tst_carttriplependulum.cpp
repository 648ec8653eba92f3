// SPDX-License-Identifier: MIT
// Cart triple inverted pendulum against mechanics the test does itself: the Lagrangian of three
// uniform rods on a cart written from the rods' positions (no lumped constants), the
// Euler–Lagrange equations evaluated from it by finite differences, the energy from the same
// positions, slope bounds and b(0) worked by hand in exact fractions, and the limit in which the
// top rod's mass vanishes, where the plant must become the cart double pendulum.
#include "CoreTestTypes.h"
#include "EnergyDrift.h"
#include "Near.h"
#include "plants/CartDoublePendulum.h"
#include "plants/CartTriplePendulum.h"
#include "sim/PaperCases.h"
#include "sim/Scenario.h"

#include <Eigen/Dense>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace hsmc::core;
using Params = CartTriplePendulum::Parameters;
Q_DECLARE_METATYPE(Params)

namespace {
constexpr double pi = std::numbers::pi;
using Vec4 = Eigen::Vector4d;

// q = (th1, th2, th3, xc) from the controller's x (x1 = th3 − th2, x3 = th2 − th1, x5 = th1,
// x7 = xc), written from the convention, not from the plant's helper.
Vec4 positions(const State& x)
{
    return {x[4], x[2] + x[4], x[0] + x[2] + x[4], x[6]};
}
Vec4 rates(const State& x)
{
    return {x[5], x[3] + x[5], x[1] + x[3] + x[5], x[7]};
}

// L = T − V from the rods' centres of mass and spins: rod j's centre is half-way along it, its
// inertia about the centre m l²/12; every joint is at the tip of the rod below.
double lagrangian(const Params& p, const Vec4& q, const Vec4& dq)
{
    const double m[3] = {p.m1, p.m2, p.m3}, l[3] = {p.l1, p.l2, p.l3};
    double jx = q[3], jy = 0.0, jvx = dq[3], jvy = 0.0;  // the joint at the bottom of rod j
    double kinetic = 0.5 * p.cartMass * dq[3] * dq[3], potential = 0.0;
    for (int j = 0; j < 3; ++j) {
        const double s = std::sin(q[j]), c = std::cos(q[j]);
        const double cy = jy + l[j] / 2 * c;  // the centre's height (its x enters through vx)
        const double vx = jvx + l[j] / 2 * c * dq[j], vy = jvy - l[j] / 2 * s * dq[j];
        kinetic += 0.5 * m[j] * (vx * vx + vy * vy) + 0.5 * (m[j] * l[j] * l[j] / 12) * dq[j] * dq[j];
        potential += m[j] * p.g * cy;
        jx += l[j] * s;
        jy += l[j] * c;
        jvx += l[j] * c * dq[j];
        jvy -= l[j] * s * dq[j];
    }
    return kinetic - potential;
}

double referenceEnergy(const Params& p, const State& x)
{
    // E = T + V = 2T − L, and T is the part of L quadratic in the rates: T = L(q, q') − L(q, 0).
    const Vec4 q = positions(x), dq = rates(x);
    const double kinetic = lagrangian(p, q, dq) - lagrangian(p, q, Vec4::Zero());
    return kinetic - lagrangian(p, q, Vec4::Zero());
}

// q'' from d/dt ∂L/∂q' − ∂L/∂q = Q with Q = (0, 0, 0, u), all derivatives of L by central
// differences. L is quadratic in q', so the momenta p = ∂L/∂q' and the mass matrix ∂²L/∂q'² are
// exact for any step (unit steps); the derivatives along q use small steps.
Vec4 eulerLagrange(const Params& p, const Vec4& q, const Vec4& dq, double u)
{
    auto momentum = [&](const Vec4& qq, const Vec4& v) {
        Vec4 out;
        for (int i = 0; i < 4; ++i) {
            const Vec4 e = Vec4::Unit(i);
            out[i] = (lagrangian(p, qq, v + e) - lagrangian(p, qq, v - e)) / 2.0;
        }
        return out;
    };
    Eigen::Matrix4d mass;
    for (int j = 0; j < 4; ++j) {
        const Vec4 e = Vec4::Unit(j);
        mass.col(j) = (momentum(q, dq + e) - momentum(q, dq - e)) / 2.0;
    }
    // d/dt p = M q'' + (∂p/∂q) q': the second part is p's derivative along q' at fixed rates.
    const double eps = 1e-5;
    const Vec4 dpAlong = (momentum(q + eps * dq, dq) - momentum(q - eps * dq, dq)) / (2 * eps);
    Vec4 dLdq;
    for (int k = 0; k < 4; ++k) {
        const Vec4 e = 1e-6 * Vec4::Unit(k);
        dLdq[k] = (lagrangian(p, q + e, dq) - lagrangian(p, q - e, dq)) / 2e-6;
    }
    const Vec4 forces(0.0, 0.0, 0.0, u);
    return mass.ldlt().solve(forces + dLdq - dpAlong);
}

// The controller's accelerations (x1'', x3'', x5'', x7'') from the physical ones.
Vec4 toController(const Vec4& ddq)
{
    return {ddq[2] - ddq[1], ddq[1] - ddq[0], ddq[0], ddq[3]};
}

Params edited()
{
    Params p;
    p.cartMass = 2.5;
    p.m1 = 0.7;
    p.m2 = 0.4;
    p.m3 = 0.25;
    p.l1 = 0.3;
    p.l2 = 0.2;
    p.l3 = 0.15;
    return p;
}

double maxAbsAfter(const std::vector<Sample>& rows, int j, double from)
{
    double m = 0.0;
    for (const Sample& r : rows)
        if (r.t >= from) m = std::max(m, std::abs(r.x[j]));
    return m;
}
}  // namespace

class TestCartTriplePendulum : public QObject {
    Q_OBJECT
private slots:
    void handWorkedNumbers();
    void dynamicsMatchesLagrangian_data();
    void dynamicsMatchesLagrangian();
    void massMatrixMatchesLagrangian();
    void reducesToDoubleWhenTopRodVanishes();
    void energyMatchesLagrangian();
    void energyConserved_data();
    void energyConserved();
    void poseGeometry();
    void namesUnitsAndRegistry();
    void defaultCaseStabilises_data();
    void defaultCaseStabilises();
};

void TestCartTriplePendulum::handWorkedNumbers()
{
    // Nominal plant (M = m_i = 1 kg, l_i = 0.1 m): M(0) has the entries (by hand from the rods)
    // θθ block [[7/300, 3/200, 1/200], [3/200, 4/300, 1/200], [1/200, 1/200, 1/300]], θ–cart
    // couplings (1/4, 3/20, 1/20), cart 4 kg. Solved exactly in fractions:
    //   M(0)⁻¹ e_xc = (−660, 180, −60, 52)/67, so b(0) = (−240, 840, −660, 52)/67 in x1, x3, x5, x7;
    //   the rigid tilt g M(0)⁻¹ (1/4, 3/20, 1/20, 0) = g (2640, −720, 240, −141)/67.
    const CartTriplePendulum plant;
    const Dynamics fb = plant.dynamics(State{});
    const double b0[] = {-240.0 / 67, 840.0 / 67, -660.0 / 67, 52.0 / 67};
    for (int i = 0; i < 4; ++i) {
        HSMC_COMPARE_NEAR(fb.b[i], b0[i], 1e-12, QString("b%1").arg(i + 1));
        HSMC_COMPARE_NEAR(fb.f[i], 0.0, 1e-12, QString("f%1 upright").arg(i + 1));
    }
    const SubVec c0 = plant.slopeBounds();
    const double tilt[] = {2640.0, 720.0, 240.0, 141.0};
    for (int i = 0; i < 4; ++i) HSMC_COMPARE_NEAR(c0[i], 9.81 * tilt[i] / 67, 1e-10, QString("c%10").arg(i + 1));
    // The default case's slopes are inside their bounds.
    for (int i = 0; i < 4; ++i) QVERIFY(paperCase(plant.id()).c[i] < c0[i]);
}

void TestCartTriplePendulum::dynamicsMatchesLagrangian_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<State>("x");
    QTest::addColumn<double>("u");
    QTest::newRow("default x0, pushed") << Params{} << paperCase("cart-triple-pendulum").x0 << 3.0;
    QTest::newRow("large angles, fast") << Params{} << State{1.4, -6.0, -0.9, 8.0, 0.3, -2.0, 0.5, 1.0} << -2.0;
    QTest::newRow("rods hanging") << Params{} << State{0.2, 1.0, 0.3, -3.0, pi - 0.1, 0.5, -1.0, 0.5} << 0.0;
    QTest::newRow("edited, unequal rods") << edited() << State{0.5, 2.0, -0.7, -1.5, 0.2, 1.0, 0.1, -0.3} << 5.0;
    // Random states: angles anywhere, rates up to 5 rad/s, forces up to 10 N (seeded: reproducible).
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> angle(-pi, pi), rate(-5.0, 5.0), force(-10.0, 10.0);
    for (int r = 0; r < 8; ++r) {
        State x{};
        for (int i = 0; i < 3; ++i) {
            x[2 * i] = angle(rng);
            x[2 * i + 1] = rate(rng);
        }
        x[6] = angle(rng) / pi;
        x[7] = rate(rng);
        QTest::addRow("random %d", r) << (r % 2 ? edited() : Params{}) << x << force(rng);
    }
}

void TestCartTriplePendulum::dynamicsMatchesLagrangian()
{
    QFETCH(Params, p);
    QFETCH(State, x);
    QFETCH(double, u);
    const Dynamics fb = CartTriplePendulum(p).dynamics(x);
    const Vec4 ref = toController(eulerLagrange(p, positions(x), rates(x), u));
    const double scale = 1.0 + ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < 4; ++i) {
        const double acc = fb.f[i] + fb.b[i] * u;
        HSMC_COMPARE_NEAR(acc, ref[i], 1e-6 * scale, QString("x%1'' = f + b u").arg(2 * i + 1));
    }
}

void TestCartTriplePendulum::massMatrixMatchesLagrangian()
{
    // The kinetic energy ½ ẋᵀ M ẋ over the controller's rates: T from the rods for one rate set.
    const Params p = edited();
    const CartTriplePendulum plant(p);
    const State x{0.3, -1.0, 0.4, 2.0, -0.2, 0.7, 0.1, -0.5};
    const auto m = plant.massMatrix(x);
    double quadratic = 0.0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) quadratic += 0.5 * x[2 * r + 1] * m[4 * r + c] * x[2 * c + 1];
    const Vec4 q = positions(x);
    const double kinetic = lagrangian(p, q, rates(x)) - lagrangian(p, q, Vec4::Zero());
    HSMC_COMPARE_NEAR(quadratic, kinetic, 1e-12);
    // M⁻¹ applied to the input direction is b (Plant::forcedAcceleration).
    const SubVec a = plant.forcedAcceleration(x, plant.inputDirection());
    const Dynamics fb = plant.dynamics(x);
    for (int i = 0; i < 4; ++i) HSMC_COMPARE_NEAR(a[i], fb.b[i], 1e-10);
}

void TestCartTriplePendulum::reducesToDoubleWhenTopRodVanishes()
{
    // With m3 → 0 the top rod carries nothing: the lower rods and the cart move as the cart double
    // pendulum (SPEC §5.2: x1 = th2 − th1, x3 = th1, x5 = x), whatever the top rod does. Its terms
    // scale with m3, so the difference is of order m3.
    Params p;
    p.m3 = 1e-9;
    const CartTriplePendulum triple(p);
    const CartDoublePendulum twin;
    const State x{0.7, -3.0, 0.3, 1.5, -0.4, 2.0, 0.2, -1.0};
    const State y{0.3, 1.5, -0.4, 2.0, 0.2, -1.0};  // the same lower rods and cart
    const Dynamics a = triple.dynamics(x), b = twin.dynamics(y);
    for (int i = 0; i < 3; ++i) {
        HSMC_COMPARE_NEAR(a.f[i + 1], b.f[i], 1e-6 * (1 + std::abs(b.f[i])), QString("f%1").arg(i + 1));
        HSMC_COMPARE_NEAR(a.b[i + 1], b.b[i], 1e-6 * (1 + std::abs(b.b[i])), QString("b%1").arg(i + 1));
    }
    // The slope-bound rule in that limit gives SPEC §4's 294.30 and 98.10 for the rods and 13.08
    // (the re-derived c30) for the cart.
    const SubVec c0 = triple.slopeBounds();
    HSMC_COMPARE_NEAR(c0[0], 294.30, 5e-3);
    HSMC_COMPARE_NEAR(c0[1], 98.10, 5e-3);
    HSMC_COMPARE_NEAR(c0[3], 13.08, 5e-3);
}

void TestCartTriplePendulum::energyMatchesLagrangian()
{
    const CartTriplePendulum plant(edited());
    const State x{0.3, -1.0, 0.4, 2.0, -0.2, 0.7, 0.1, -0.5};
    HSMC_COMPARE_NEAR(plant.energy(x), referenceEnergy(edited(), x), 1e-12);
    // Upright at rest: g Σ m_j (height of rod j's centre) = 9.81 (0.05 + 0.15 + 0.25) J.
    HSMC_COMPARE_NEAR(CartTriplePendulum().energy(State{}), 9.81 * 0.45, 1e-12);
}

void TestCartTriplePendulum::energyConserved_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<State>("x0");
    QTest::newRow("falls from near upright") << Params{} << State{0.2, 0, -0.3, 0, 0.4, 0, 0, 0};
    QTest::newRow("thrown, cart moving") << Params{} << State{1.0, -5.0, -0.5, 4.0, 0.3, 2.0, 0, 1.0};
    QTest::newRow("edited, unequal rods") << edited() << State{0.8, 0, 0.6, 1.0, -0.4, 0, 0, 0};
}

void TestCartTriplePendulum::energyConserved()
{
    // u = 0, d = 0: the test's own energy is constant along the plant's f. RK4 over 3 s with
    // h = 2e-5 s (the 0.1 m rods swing at tens of rad/s); the drift is measured against the
    // upright rods' potential energy.
    QFETCH(Params, p);
    QFETCH(State, x0);
    const CartTriplePendulum plant(p);
    const double scale = referenceEnergy(p, State{});
    State x = x0;
    const double worst = hsmc::test::worstEnergyDrift(
        plant, [&](const State& s) { return referenceEnergy(p, s); }, x, 2e-5, 150000, 500, scale);
    QVERIFY2(worst < 1e-8, qPrintable(QString("relative energy drift %1").arg(worst)));
    QVERIFY(std::abs(x[4] - x0[4]) > 0.1);  // the lower rod really moved
}

void TestCartTriplePendulum::poseGeometry()
{
    // th1 = π/2 (lower rod along +x), th2 = 0 (middle rod up), th3 = −π/2 (upper rod towards −x),
    // cart at 0.5: x5 = th1, x3 = th2 − th1, x1 = th3 − th2.
    const CartTriplePendulum plant;
    const State x{-pi / 2, 0, -pi / 2, 0, pi / 2, 0, 0.5, 0};
    const PlantPose pose = plant.pose(x);
    QVERIFY(pose.onCart);
    QCOMPARE(pose.chainSize, 4);
    const double expected[4][2] = {{0.5, 0.0}, {0.6, 0.0}, {0.6, 0.1}, {0.5, 0.1}};
    for (int k = 0; k < 4; ++k) {
        HSMC_COMPARE_NEAR(pose.chain[k].x, expected[k][0], 1e-12, QString("point %1 x").arg(k));
        HSMC_COMPARE_NEAR(pose.chain[k].y, expected[k][1], 1e-12, QString("point %1 y").arg(k));
    }
    HSMC_COMPARE_NEAR(plant.reach(), 0.3, 1e-12);
    // The envelope's angles are the absolute rod angles: th1 = x5, th2 = x3 + x5, th3 = x1 + x3 + x5.
    const auto env = plant.envelope();
    QCOMPARE(env.size(), std::size_t(4));
    const Vec4 q = positions(x);
    for (int k = 0; k < 4; ++k) {
        double v = 0.0;
        for (int j = 0; j < 8; ++j) v += env[k].weights[j] * x[j];
        HSMC_COMPARE_NEAR(v, q[k], 1e-15, QString(env[k].name.data()));
    }
}

void TestCartTriplePendulum::namesUnitsAndRegistry()
{
    const auto plant = makePlant("cart-triple-pendulum", {{"m3", 0.5}});
    QCOMPARE(plant->subsystems(), 4);
    QCOMPARE(plant->parameters()[3].name, std::string("m3"));
    QCOMPARE(plant->parameters()[3].value, 0.5);
    const char* units[] = {"rad", "rad/s", "rad", "rad/s", "rad", "rad/s", "m", "m/s"};
    for (int j = 0; j < 8; ++j) QCOMPARE(plant->stateUnit(j), std::string(units[j]));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)plant->stateName(8));
    QCOMPARE(plant->jointKey(0), std::string_view("joint3"));
    QCOMPARE(plant->jointKey(3), std::string_view("cart"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("cart-triple-pendulum", {{"l3", -1.0}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("cart-triple-pendulum", {{"l4", 1.0}}));
}

void TestCartTriplePendulum::defaultCaseStabilises_data()
{
    QTest::addColumn<double>("k1");
    QTest::newRow("HRFSMC k1 = 0.01") << 0.01;
    QTest::newRow("HRFSMC k1 = 5") << 5.0;
}

void TestCartTriplePendulum::defaultCaseStabilises()
{
    // The default case from its x0 (rods a few hundredths of a rad off upright) with the
    // disturbance on: both lanes keep every rod and the cart inside the envelope (a fall stops
    // the run) and bring the angles to a tenth of x0's largest, 0.003 rad, over the last second.
    QFETCH(double, k1);
    const Scenario s = Scenario::paper("cart-triple-pendulum", k1);
    QVERIFY(s.sim.disturbance && s.sim.amplitude > 0.0);
    Simulator sim = makeSimulator(s);
    std::vector<std::vector<Sample>> trace(sim.lanes());
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        for (std::size_t l = 0; l < rows.size(); ++l) trace[l].push_back(rows[l]);
    });
    QVERIFY2(sim.status() == RunStatus::Running, sim.message().c_str());
    QCOMPARE(trace[0].size(), std::size_t(s.duration / s.sim.ts + 1.5));
    for (std::size_t lane = 0; lane < 2; ++lane) {
        for (int j = 0; j < 6; j += 2) {
            const double end = maxAbsAfter(trace[lane], j, s.duration - 1.0);
            QVERIFY2(
                end < 3e-3,
                qPrintable(QString("lane %1 x%2 reaches %3 in the last second").arg(lane + 1).arg(j + 1).arg(end)));
        }
        QVERIFY2(maxAbsAfter(trace[lane], 6, 0.0) < s.sim.trackLimit, "the cart left the track");
    }
}

QTEST_APPLESS_MAIN(TestCartTriplePendulum)
#include "tst_carttriplependulum.moc"
