// SPDX-License-Identifier: MIT
// The cart-pole (plants/CartPole) against physics worked out here, not the plant's expressions:
// its Lagrangian written from the kinematics of the cart and of each point of the uniform pole
// (Euler–Lagrange by finite differences, LagrangeCheck.h), R. V. Florian's (2007) closed-form
// frictionless equations, energy conservation, hand-computed slope bounds, the closed loop of the
// lab's default case under both controllers with the disturbance on, and the factory's overrides.
// Convention (Help ▸ Cart-pole): x = [th, th', xc, xc'], th from upright, positive towards +x.
#include "CoreTestTypes.h"
#include "EnergyDrift.h"
#include "LagrangeCheck.h"
#include "Near.h"
#include "plants/CartPole.h"
#include "plants/PlantRegistry.h"
#include "sim/PaperCases.h"
#include "sim/Scenario.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace hsmc::core;
using Params = CartPole::Parameters;
using hsmc::test::Vec;
Q_DECLARE_METATYPE(Params)

namespace {
constexpr double pi = std::numbers::pi;

// L = T − V of the cart (a point mass M at (xc, 0)) and the pole (density m / 2l along s ∈ [0, 2l],
// the point at s at (xc + s sin th, s cos th), so its velocity is (xc' + s cos th th', −s sin th th')).
double lagrangian(const Params& p, const Vec<2>& q, const Vec<2>& v)
{
    const double th = q(0), dth = v(0), dx = v(1);
    const double rho = p.m / (2 * p.l);
    const double T = 0.5 * p.cartMass * dx * dx + hsmc::test::alongRod(2 * p.l, [&](double s) {
                         const double vx = dx + s * std::cos(th) * dth, vz = -s * std::sin(th) * dth;
                         return 0.5 * rho * (vx * vx + vz * vz);
                     });
    const double V = hsmc::test::alongRod(2 * p.l, [&](double s) { return rho * p.g * s * std::cos(th); });
    return T - V;
}
double energyFromKinematics(const Params& p, const State& x)
{
    // T + V = L + 2V, with V from the same kinematics: T − V at rest is −V.
    const Vec<2> q(x[0], x[2]), v(x[1], x[3]);
    const double minusV = lagrangian(p, q, Vec<2>::Zero());
    return lagrangian(p, q, v) - 2 * minusV;
}

// [th'', xc''] for force F by the Euler–Lagrange equations of `lagrangian`.
Vec<2> lagrangeAcceleration(const Params& p, const State& x, double F)
{
    return hsmc::test::eulerLagrangeAcceleration<2>(
        [&](const Vec<2>& q, const Vec<2>& v) { return lagrangian(p, q, v); }, Vec<2>(x[0], x[2]), Vec<2>(x[1], x[3]),
        Vec<2>(0.0, F));
}

// Florian (2007), eqs. 23 and 24 with no friction (the form Barto et al. print, corrected):
//   th'' = [g sin th + cos th (−F − m l th'² sin th)/(M + m)] / [l (4/3 − m cos² th/(M + m))]
//   xc'' = [F + m l (th'² sin th − th'' cos th)] / (M + m)
Vec<2> florian(const Params& p, const State& x, double F)
{
    const double M = p.cartMass, m = p.m, l = p.l, g = p.g;
    const double s = std::sin(x[0]), c = std::cos(x[0]), w = x[1];
    const double thdd = (g * s + c * (-F - m * l * w * w * s) / (M + m)) / (l * (4.0 / 3.0 - m * c * c / (M + m)));
    const double xdd = (F + m * l * (w * w * s - thdd * c)) / (M + m);
    return {thdd, xdd};
}

Params edited()
{
    Params p;
    p.cartMass = 2.5;
    p.m = 0.4;
    p.l = 0.3;
    p.g = 9.81;
    return p;
}
}  // namespace

class TestCartPole : public QObject {
    Q_OBJECT
private slots:
    void dynamicsMatchLagrangian_data();
    void dynamicsMatchLagrangian();
    void dynamicsMatchFlorian();
    void massMatrixIsTheKineticEnergy();
    void energyConserved_data();
    void energyConserved();
    void slopeBoundsByHand();
    void lawTurnsSingularWhereTheHelpSays();
    void defaultCaseSettles_data();
    void defaultCaseSettles();
    void poseAndNames();
    void overridesAndRefusals();
};

void TestCartPole::dynamicsMatchLagrangian_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<int>("seed");
    QTest::newRow("nominal") << Params{} << 1;
    QTest::newRow("edited") << edited() << 2;
}

void TestCartPole::dynamicsMatchLagrangian()
{
    // f + b u at random states (any angle, fast rates) and forces against the Euler–Lagrange
    // accelerations. Tolerance: the finite differences' O(hq²) error, ≈ 1e-8 relative.
    QFETCH(Params, p);
    QFETCH(int, seed);
    const CartPole plant(p);
    std::mt19937 gen(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> angle(-pi, pi), rate(-8.0, 8.0), pos(-1.0, 1.0), force(-20.0, 20.0);
    for (int n = 0; n < 50; ++n) {
        const State x{angle(gen), rate(gen), pos(gen), rate(gen)};
        const double u = force(gen);
        const Dynamics fb = plant.dynamics(x);
        const Vec<2> ref = lagrangeAcceleration(p, x, u);
        for (int i = 0; i < 2; ++i) {
            const double got = fb.f[i] + fb.b[i] * u;
            HSMC_COMPARE_NEAR(got, ref(i), 1e-6 * (1 + std::abs(ref(i))),
                              QString("state %1, x'%2").arg(n).arg(2 * i + 2));
        }
        // b alone: the change of the acceleration per newton.
        const Vec<2> ref0 = lagrangeAcceleration(p, x, 0.0), ref1 = lagrangeAcceleration(p, x, 1.0);
        for (int i = 0; i < 2; ++i) HSMC_COMPARE_NEAR(fb.b[i], ref1(i) - ref0(i), 1e-6 * (1 + std::abs(fb.b[i])));
    }
}

void TestCartPole::dynamicsMatchFlorian()
{
    const Params nominal;
    // At the upright, by hand from Florian's forms: b1 = ∂th''/∂F = −1/((M + m) l (4/3 − m/(M + m)))
    // = −1/(1.1 · 0.5 · 1.242424) = −1.463415 and b2 = ∂xc''/∂F = (1 − m l b1)/(M + m) = 1.073171/1.1 = 0.975610.
    const Dynamics fb0 = CartPole().dynamics(State{});
    HSMC_COMPARE_NEAR(fb0.b[0], -1.0 / (1.1 * 0.5 * (4.0 / 3.0 - 0.1 / 1.1)), 1e-12);
    HSMC_COMPARE_NEAR(fb0.b[0], -1.463415, 1e-6);
    HSMC_COMPARE_NEAR(fb0.b[1], 0.975610, 1e-6);
    for (const Params& p : {nominal, edited()}) {
        const CartPole plant(p);
        std::mt19937 gen(7);
        std::uniform_real_distribution<double> angle(-pi, pi), rate(-8.0, 8.0), force(-20.0, 20.0);
        for (int n = 0; n < 50; ++n) {
            const State x{angle(gen), rate(gen), 0.3, rate(gen)};
            const double u = force(gen);
            const Dynamics fb = plant.dynamics(x);
            const Vec<2> ref = florian(p, x, u);
            for (int i = 0; i < 2; ++i)
                HSMC_COMPARE_NEAR(fb.f[i] + fb.b[i] * u, ref(i), 1e-11 * (1 + std::abs(ref(i))));
        }
    }
}

void TestCartPole::massMatrixIsTheKineticEnergy()
{
    // ½ vᵀ M v is the kinetic energy of the kinematics (T = L + V, V = −L at rest).
    const Params p = edited();
    const CartPole plant(p);
    const State x{0.7, -2.0, 0.1, 1.5};
    const auto mm = plant.massMatrix(x);
    const double T = 0.5 * (mm[0] * x[1] * x[1] + 2 * mm[1] * x[1] * x[3] + mm[3] * x[3] * x[3]);
    const Vec<2> q(x[0], x[2]);
    const double Tref = lagrangian(p, q, Vec<2>(x[1], x[3])) - lagrangian(p, q, Vec<2>::Zero());
    HSMC_COMPARE_NEAR(T, Tref, 1e-13);
    QCOMPARE(mm[1], mm[2]);
    HSMC_COMPARE_NEAR(plant.energy(x), energyFromKinematics(p, x), 1e-13);
}

void TestCartPole::energyConserved_data()
{
    QTest::addColumn<Params>("p");
    QTest::addColumn<State>("x0");
    QTest::newRow("falls from near upright") << Params{} << State{0.2, 0, 0, 0};
    QTest::newRow("swinging through the bottom, cart moving") << Params{} << State{pi / 2, 3.0, 0, 0.5};
    QTest::newRow("edited, thrown") << edited() << State{-1.0, -6.0, 0, 2.0};
}

void TestCartPole::energyConserved()
{
    // u = 0, d = 0: T + V of the kinematics stays constant. RK4 over 5 s with h = 1e-4 s; the
    // drift is measured against m g l, the upright pole's potential energy. RK4's own error here
    // is O(h⁴), below 1e-12 of it (measured 7e-14 … 4e-13); the bound 1e-10 leaves room.
    QFETCH(Params, p);
    QFETCH(State, x0);
    const CartPole plant(p);
    State x = x0;
    const double worst = hsmc::test::worstEnergyDrift(
        plant, [&](const State& s) { return energyFromKinematics(p, s); }, x, 1e-4, 50000, 100, p.m * p.g * p.l);
    QVERIFY2(worst < 1e-10, qPrintable(QString("relative energy drift %1").arg(worst)));
    QVERIFY(std::abs(x[0] - x0[0]) + std::abs(x[1] - x0[1]) > 0.1);  // the pole really moved
}

void TestCartPole::slopeBoundsByHand()
{
    // c_i0 = |∂f_i/∂x1| at the upright. By hand with M = 1, m = 0.1, l = 0.5, g = 9.8:
    //   Δ = l (4/3 (M + m) − m) = 0.5 · (1.466667 − 0.1) = 0.683333,
    //   c10 = g (M + m)/Δ = 10.78/0.683333 = 15.7756,  c20 = m g l/Δ = 0.49/0.683333 = 0.717073.
    const SubVec c0 = CartPole().slopeBounds();
    HSMC_COMPARE_NEAR(c0[0], 15.7756, 1e-4);
    HSMC_COMPARE_NEAR(c0[1], 0.717073, 1e-6);
    // The same rule on the test's own Lagrangian: ∂(th'', xc'')/∂th at rest by central differences.
    for (const Params& p : {Params{}, edited()}) {
        const double h = 1e-4;
        const Vec<2> up = lagrangeAcceleration(p, State{h, 0, 0, 0}, 0.0);
        const Vec<2> down = lagrangeAcceleration(p, State{-h, 0, 0, 0}, 0.0);
        const SubVec got = CartPole(p).slopeBounds();
        for (int i = 0; i < 2; ++i) {
            const double ref = std::abs((up(i) - down(i)) / (2 * h));
            HSMC_COMPARE_NEAR(got[i], ref, 1e-6 * ref);
        }
    }
    // The default case's slopes are inside.
    const PaperCase& pc = paperCase("cart-pole");
    for (int i = 0; i < 2; ++i) QVERIFY(pc.c[i] > 0 && pc.c[i] < c0[i]);
}

void TestCartPole::lawTurnsSingularWhereTheHelpSays()
{
    // Σ α_i b_i(θ) = λ1 b1 + b2 ∝ 4l/3 − λ1 cos θ: with l = 0.5 and the default λ1 = 1 it is
    // zero at cos θ = 2/3, θ = 0.8411 rad (Help ▸ Cart-pole), negative inside, positive outside.
    const CartPole plant;
    const double lambda1 = paperCase("cart-pole").lambda[0];
    QCOMPARE(lambda1, 1.0);
    const auto den = [&](double th) {
        const Dynamics fb = plant.dynamics(State{th, 0, 0, 0});
        return lambda1 * fb.b[0] + fb.b[1];
    };
    HSMC_COMPARE_NEAR(den(0.0), -0.487805, 1e-6);  // 0.975610 − 1.463415
    QVERIFY(den(0.8411 - 1e-3) < 0 && den(0.8411 + 1e-3) > 0);
    QVERIFY(den(-0.8411 + 1e-3) < 0 && den(-0.8411 - 1e-3) > 0);
}

void TestCartPole::defaultCaseSettles_data()
{
    QTest::addColumn<QString>("controller");
    QTest::newRow("hrsmc") << "hrsmc";
    QTest::newRow("hrfsmc") << "hrfsmc";
}

void TestCartPole::defaultCaseSettles()
{
    // The lab's default case (pole 0.15 rad off, disturbance ±0.1 on every subsystem): the run
    // reaches its end, the pole never leaves ±π/2 and the cart never leaves its ±1 m track, and
    // from 7 s on both positions are within 0.01 (rad, m) of the upright and the track's centre.
    QFETCH(QString, controller);
    const Scenario s = Scenario::paper("cart-pole");
    QVERIFY(s.sim.disturbance && s.sim.amplitude == 0.1);
    QCOMPARE(s.x0[0], 0.15);
    Simulator sim = makeSingle(s, *findLane(s, controller.toStdString()));
    double peakAngle = 0, peakCart = 0, late = 0, lastT = -1;
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        const State& x = rows[0].x;
        lastT = rows[0].t;
        peakAngle = std::max(peakAngle, std::abs(x[0]));
        peakCart = std::max(peakCart, std::abs(x[2]));
        if (rows[0].t >= 7.0) late = std::max({late, std::abs(x[0]), std::abs(x[2])});
    });
    QVERIFY2(sim.status() == RunStatus::Running, sim.message().c_str());
    QVERIFY(std::abs(lastT - s.duration) < 1e-9);  // the row at t = duration was published
    QVERIFY2(peakAngle < pi / 2 && peakCart < 1.0, qPrintable(QString("%1 %2").arg(peakAngle).arg(peakCart)));
    QVERIFY2(late < 0.01, qPrintable(QString("late |x| %1").arg(late)));
}

void TestCartPole::poseAndNames()
{
    const CartPole plant;
    // th = π/2: the pole lies towards +x from the cart at xc = 0.25; the tip 2l = 1 m away.
    const PlantPose pose = plant.pose(State{pi / 2, 0, 0.25, 0});
    QVERIFY(pose.onCart && !pose.spatial);
    QCOMPARE(pose.chainSize, 2);
    HSMC_COMPARE_NEAR(pose.chain[0].x, 0.25, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain[1].x, 1.25, 1e-15);
    HSMC_COMPARE_NEAR(pose.chain[1].y, 0.0, 1e-15);
    HSMC_COMPARE_NEAR(plant.reach(), 1.0, 1e-15);
    QCOMPARE(plant.id(), std::string_view("cart-pole"));
    QCOMPARE(plant.subsystems(), 2);
    QCOMPARE(plant.inputUnit(), std::string_view("N"));
    QCOMPARE(plant.stateUnit(2), std::string("m"));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, (void)plant.stateName(4));
    QCOMPARE(plant.envelope().size(), std::size_t(2));
    QCOMPARE(plant.jointKey(1), std::string_view("cart"));
    // The force pushes the cart along x3 only.
    QCOMPARE(plant.inputDirection()[0], 0.0);
    QCOMPARE(plant.inputDirection()[1], 1.0);
}

void TestCartPole::overridesAndRefusals()
{
    const auto plant = makePlant("cart-pole", {{"m", 0.2}, {"l", 0.25}});
    const auto params = plant->parameters();
    QCOMPARE(params.size(), std::size_t(4));
    QCOMPARE(params[1].name, std::string("m"));
    QCOMPARE(params[1].value, 0.2);
    QCOMPARE(params[2].value, 0.25);
    HSMC_COMPARE_NEAR(plant->reach(), 0.5, 1e-15);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("cart-pole", {{"m", -0.1}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("cart-pole", {{"l", 0.0}}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makePlant("cart-pole", {{"M", std::nan("")}}));
    try {
        (void)makePlant("cart-pole", {{"m1", 1.0}});
        QFAIL("an unknown parameter was accepted");
    } catch (const std::invalid_argument& e) {
        QVERIFY(QString(e.what()).contains("m1") && QString(e.what()).contains("cart-pole"));
    }
}

QTEST_APPLESS_MAIN(TestCartPole)
#include "tst_cartpole.moc"
