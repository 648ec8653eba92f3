// SPDX-License-Identifier: MIT
// The HRSMC / HRFSMC law (SPEC §2–3) against its formula, written again in this test, and against
// the theory it was designed for: with |Σ alpha_i d_i| <= D the law gives
//   S_n S_n' <= −k S_n² − eta |S_n|   at every sample instant (SPEC §2),
// where S_n' is evaluated from the plant's own derivative at the sample.
#include "CoreTestTypes.h"
#include "Near.h"
#include "control/FuzzyGain.h"
#include "control/Hrfsmc.h"
#include "control/Hrsmc.h"
#include "control/SlidingModeController.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <QtTest>

#include <cmath>

using namespace hsmc::core;
Q_DECLARE_METATYPE(hsmc::core::MismatchTerm)

namespace {
// SPEC §2: u = [−Σ alpha_i (c_i x_{2i} + f_i) − k S_n − eta sgn(S_n) − D m(S_n)] / Σ alpha_i b_i.
struct Expected {
    double u, ueq, ureach, uswitch, umismatch, Sn, D, den, eta;
};
Expected expectedLaw(const ControllerParams& p, bool fuzzy, const State& x, const Dynamics& fb)
{
    Expected e{};
    double alpha[3] = {1, 1, 1};
    for (int i = 0; i < p.n; ++i)
        for (int j = i; j < p.n - 1; ++j) alpha[i] *= p.lambda[j];
    double num = 0;
    for (int i = 0; i < p.n; ++i) {
        e.Sn += alpha[i] * (p.c[i] * x[2 * i] + x[2 * i + 1]);
        num -= alpha[i] * (p.c[i] * x[2 * i + 1] + fb.f[i]);
        e.den += alpha[i] * fb.b[i];
        e.D += std::abs(alpha[i]) * p.dbar[i];
    }
    e.eta = fuzzy ? FuzzyGain::eta(p.fuzzy, p.sScale, e.Sn) : p.eta;
    const double m = p.mismatch == MismatchTerm::Sgn   ? sgn(e.Sn)
                     : p.mismatch == MismatchTerm::Sat ? sat(e.Sn / p.sScale)
                                                       : 0.0;
    e.ueq = num / e.den;
    e.ureach = -p.k * e.Sn / e.den;
    e.uswitch = -e.eta * sgn(e.Sn) / e.den;
    e.umismatch = -e.D * m / e.den;
    e.u = (num - p.k * e.Sn - e.eta * sgn(e.Sn) - e.D * m) / e.den;
    return e;
}

bool close(double a, double b, double scale)
{
    return std::abs(a - b) <= 1e-12 * (1.0 + scale);
}
}  // namespace

class TestSlidingModeController : public QObject {
    Q_OBJECT
private slots:
    void lawMatchesSpec_data();
    void lawMatchesSpec();
    void sgnOfZeroIsZero_data();
    void sgnOfZeroIsZero();
    void reachingIdentity_data();
    void reachingIdentity();
    void lyapunovAlongTrace_data();
    void lyapunovAlongTrace();
    void singularLawReported();
    void mismatchTerms_data();
    void mismatchTerms();
    void invalidParams();
    void factoryAndMemory();
};

void TestSlidingModeController::lawMatchesSpec_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    QTest::addColumn<hsmc::core::MismatchTerm>("mismatch");
    QTest::addColumn<double>("k1");
    QTest::addColumn<State>("x");
    const State pend0{0.1, 0.1, -0.1, -0.2, 0, 0};
    const State pendFar{0.6, -2.0, 1.1, 3.0, 0, 0};
    const State cart0{-0.1, 0, 0.1, 0, 0.1, 0};
    const State cartFar{0.3, 1.5, -0.4, -2.0, 0.5, 0.7};
    for (const auto& [name, id] : {std::pair{"hrsmc", "hrsmc"}, std::pair{"hrfsmc", "hrfsmc"}}) {
        const QString c = QString::fromLatin1(id);
        QTest::addRow("pendubot %s x0 sgn", name) << "pendubot" << c << MismatchTerm::Sgn << 0.01 << pend0;
        QTest::addRow("pendubot %s far sat", name) << "pendubot" << c << MismatchTerm::Sat << 5.0 << pendFar;
        QTest::addRow("pendubot %s far none", name) << "pendubot" << c << MismatchTerm::None << 5.0 << pendFar;
        QTest::addRow("cart %s x0 sgn", name) << "cart-double-pendulum" << c << MismatchTerm::Sgn << 0.01 << cart0;
        QTest::addRow("cart %s far sat", name) << "cart-double-pendulum" << c << MismatchTerm::Sat << 5.0 << cartFar;
        QTest::addRow("cart %s far none", name) << "cart-double-pendulum" << c << MismatchTerm::None << 0.01 << cartFar;
    }
}

void TestSlidingModeController::lawMatchesSpec()
{
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    QFETCH(hsmc::core::MismatchTerm, mismatch);
    QFETCH(double, k1);
    QFETCH(State, x);
    const auto pl = makePlant(plant.toStdString());
    ControllerParams p = paperParams(*pl, k1);
    p.mismatch = mismatch;
    const auto ctl = makeController(controller.toStdString(), p, *pl);
    const Dynamics fb = pl->dynamics(x);
    const ControlOutput out = ctl->compute(x, fb);
    const Expected e = expectedLaw(p, controller == "hrfsmc", x, fb);
    QVERIFY(!out.singular);
    QVERIFY2(close(out.u, e.u, std::abs(e.ueq)),
             qPrintable(QString("u = %1, SPEC gives %2").arg(out.u, 0, 'g', 17).arg(e.u, 0, 'g', 17)));
    QVERIFY(close(out.uEquivalent, e.ueq, std::abs(e.ueq)));
    QVERIFY(close(out.uReaching, e.ureach, std::abs(e.ureach)));
    QVERIFY(close(out.uSwitching, e.uswitch, std::abs(e.uswitch)));
    QVERIFY(close(out.uMismatch, e.umismatch, std::abs(e.umismatch)));
    QVERIFY(close(out.surfaces.Sn, e.Sn, std::abs(e.Sn)));
    QVERIFY(close(out.lumpedBound, e.D, e.D));
    QVERIFY(close(out.denominator, e.den, std::abs(e.den)));
    QVERIFY(close(out.eta, e.eta, e.eta));
    QCOMPARE(ctl->switchingGain(out.surfaces.Sn), out.eta);
    // The parts add up to u.
    const double parts = out.uEquivalent + out.uReaching + out.uSwitching + out.uMismatch;
    QVERIFY(close(parts, out.u, std::abs(out.uEquivalent) + std::abs(out.uSwitching)));
}

void TestSlidingModeController::sgnOfZeroIsZero_data()
{
    QTest::addColumn<QString>("controller");
    QTest::newRow("hrsmc") << "hrsmc";
    QTest::newRow("hrfsmc") << "hrfsmc";
}

void TestSlidingModeController::sgnOfZeroIsZero()
{
    // sgn(0) = 0 (SPEC §2). On s_1 = s_2 = 0 exactly (x2 = −c1 x1, x4 = −c2 x3 with x1 = x3 = 1),
    // S_n = 0 and u is the equivalent control alone. At x = 0 (an equilibrium) u = 0.
    QFETCH(QString, controller);
    const auto pl = makePlant("pendubot");
    const ControllerParams p = paperParams(*pl);
    const auto ctl = makeController(controller.toStdString(), p, *pl);
    const State onSurface{1.0, -p.c[0], 1.0, -p.c[1], 0, 0};
    const ControlOutput out = ctl->compute(onSurface, pl->dynamics(onSurface));
    QCOMPARE(out.surfaces.Sn, 0.0);
    QCOMPARE(out.uReaching, 0.0);
    QCOMPARE(out.uSwitching, 0.0);
    QCOMPARE(out.uMismatch, 0.0);
    QCOMPARE(out.u, out.uEquivalent);
    const ControlOutput atRest = ctl->compute(State{}, pl->dynamics(State{}));
    QCOMPARE(atRest.u, 0.0);
}

void TestSlidingModeController::reachingIdentity_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    QTest::addColumn<State>("x");
    QTest::addColumn<SubVec>("d");
    QTest::newRow("pendubot hrsmc") << "pendubot"
                                    << "hrsmc" << State{0.3, -0.5, -0.2, 1.0, 0, 0} << SubVec{0.1, -0.07, 0};
    QTest::newRow("pendubot hrfsmc") << "pendubot"
                                     << "hrfsmc" << State{-0.2, 0.4, 0.5, -1.5, 0, 0} << SubVec{-0.1, 0.1, 0};
    QTest::newRow("cart hrsmc") << "cart-double-pendulum"
                                << "hrsmc" << State{-0.1, 0.2, 0.1, 0.3, 0.1, -0.2} << SubVec{0.05, -0.1, 0.08};
    QTest::newRow("cart hrfsmc") << "cart-double-pendulum"
                                 << "hrfsmc" << State{0.2, -1, -0.3, 0.5, -0.4, 1} << SubVec{-0.1, 0.02, 0.1};
}

void TestSlidingModeController::reachingIdentity()
{
    // Putting u into S_n' = Σ alpha_i (c_i x_{2i} + f_i + b_i u + d_i) gives exactly
    //   S_n' = −k S_n − (eta + D) sgn(S_n) + Σ alpha_i d_i   (mismatch term sgn).
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    QFETCH(State, x);
    QFETCH(SubVec, d);
    const auto pl = makePlant(plant.toStdString());
    const ControllerParams p = paperParams(*pl, 5.0);
    const auto ctl = makeController(controller.toStdString(), p, *pl);
    const ControlOutput out = ctl->compute(x, pl->dynamics(x));
    State dx{};
    pl->derivative(x, out.u, d, dx);
    const auto& a = out.surfaces.alpha;
    double Sdot = 0, alphaD = 0, scale = 0;
    for (int i = 0; i < p.n; ++i) {
        Sdot += a[i] * (p.c[i] * dx[2 * i] + dx[2 * i + 1]);
        alphaD += a[i] * d[i];
        scale += std::abs(a[i]) * (std::abs(p.c[i] * dx[2 * i]) + std::abs(pl->dynamics(x).b[i] * out.u));
    }
    const double S = out.surfaces.Sn;
    const double expected = -p.k * S - (out.eta + out.lumpedBound) * sgn(S) + alphaD;
    HSMC_COMPARE_NEAR(Sdot, expected, 1e-12 * (1 + scale),
                      QString("S_n' = %1, theory %2").arg(Sdot, 0, 'g', 17).arg(expected, 0, 'g', 17));
}

void TestSlidingModeController::lyapunovAlongTrace_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("amplitude");
    // The paper's disturbance (|d_i| < 0.1, half of dbar) and the worst the bound allows (0.2).
    for (const char* plant : {"pendubot", "cart-double-pendulum"})
        for (double k1 : {0.01, 5.0})
            for (double amplitude : {0.1, 0.2})
                QTest::addRow("%s k1=%g |d|<%g", plant, k1, amplitude) << QString(plant) << k1 << amplitude;
}

void TestSlidingModeController::lyapunovAlongTrace()
{
    QFETCH(QString, plant);
    QFETCH(double, k1);
    QFETCH(double, amplitude);
    Scenario s = Scenario::paper(plant.toStdString(), k1);
    s.sim.amplitude = amplitude;
    Simulator sim = makeSimulator(s);
    const Plant& pl = sim.plant();
    std::size_t checked = 0, nonzero = 0;
    QString failure;
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        for (std::size_t lane = 0; lane < rows.size(); ++lane) {
            const Sample& r = rows[lane];
            const ControllerParams& p = sim.controller(lane).params();
            const Dynamics fb = pl.dynamics(r.x);
            State dx{};
            pl.derivative(r.x, r.control.u, r.d, dx);  // S_n' at the sample instant (SPEC §2)
            const auto& a = r.control.surfaces.alpha;
            double Sdot = 0, scale = 1;
            for (int i = 0; i < p.n; ++i) {
                Sdot += a[i] * (p.c[i] * dx[2 * i] + dx[2 * i + 1]);
                scale += std::abs(a[i]) * (std::abs(p.c[i] * r.x[2 * i + 1]) + std::abs(fb.f[i]) +
                                           std::abs(fb.b[i] * r.control.u) + std::abs(r.d[i]));
            }
            const double S = r.control.surfaces.Sn;
            const double lhs = S * Sdot;
            const double rhs = -p.k * S * S - r.control.eta * std::abs(S);
            ++checked;
            if (S != 0.0) ++nonzero;
            if (lhs > rhs + 1e-12 * std::abs(S) * scale && failure.isEmpty())
                failure = QString("%1 at t = %2: S_n S_n' = %3 > −k S_n² − eta|S_n| = %4")
                              .arg(sim.controller(lane).displayName().data())
                              .arg(r.t)
                              .arg(lhs, 0, 'g', 17)
                              .arg(rhs, 0, 'g', 17);
        }
    });
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    QVERIFY(sim.status() == RunStatus::Running);
    QCOMPARE(checked, 2 * (static_cast<std::size_t>(std::llround(s.duration / s.sim.ts)) + 1));
    QVERIFY(nonzero > checked * 9 / 10);  // the inequality was really exercised
}

void TestSlidingModeController::singularLawReported()
{
    // Choose lambda1 = −b2(0)/b1(0) ≈ 1.896: then Σ alpha_i b_i = lambda1 b1 + b2 = 0 at x = 0.
    const auto pl = makePlant("pendubot");
    const Dynamics fb0 = pl->dynamics(State{});
    ControllerParams p = paperParams(*pl);
    p.lambda[0] = -fb0.b[1] / fb0.b[0];
    HSMC_COMPARE_NEAR(p.lambda[0], 85.087 / 44.872, 1e-4);
    for (const char* id : {"hrsmc", "hrfsmc"}) {
        const auto ctl = makeController(id, p, *pl);
        const State x{0.01, 0.02, -0.01, 0.0, 0, 0};  // S_n ≠ 0: a finite u would be huge
        const ControlOutput out = ctl->compute(x, pl->dynamics(State{}));
        QVERIFY(out.singular);
        HSMC_COMPARE_NEAR(out.denominator, 0.0, p.singularThreshold);
        QCOMPARE(out.u, 0.0);  // reported, not divided by
        QVERIFY(std::isfinite(out.uEquivalent) && std::isfinite(out.uSwitching));
        QVERIFY(out.surfaces.Sn != 0.0);
    }
    // The paper's lambda1 = 1.826 is close to it but regular: Σ alpha b(0) = 1.826·44.872 − 85.087 ≈ −3.15.
    const ControlOutput ok = Hrsmc(paperParams(*pl)).compute(State{}, fb0);
    QVERIFY(!ok.singular);
    HSMC_COMPARE_NEAR(ok.denominator, -3.15, 0.01);
}

void TestSlidingModeController::mismatchTerms_data()
{
    QTest::addColumn<hsmc::core::MismatchTerm>("mismatch");
    QTest::addColumn<double>("sScale");
    QTest::addColumn<double>("factor");  // the expected m(S_n) as a multiple of sgn(S_n) for |S_n| = 0.05
    // SPEC §3: sgn → ±1; sat(S_n/S_scale) → 0.05/0.2 = 0.25 inside the layer, 1 outside; none → 0.
    QTest::newRow("sgn") << MismatchTerm::Sgn << 1.0 << 1.0;
    QTest::newRow("sat inside the layer") << MismatchTerm::Sat << 0.2 << 0.25;
    QTest::newRow("sat outside the layer") << MismatchTerm::Sat << 0.01 << 1.0;
    QTest::newRow("none") << MismatchTerm::None << 1.0 << 0.0;
}

void TestSlidingModeController::mismatchTerms()
{
    QFETCH(hsmc::core::MismatchTerm, mismatch);
    QFETCH(double, sScale);
    QFETCH(double, factor);
    const auto pl = makePlant("pendubot");
    ControllerParams p = paperParams(*pl);
    p.mismatch = mismatch;
    p.sScale = sScale;
    // s1 = 0 and s2 = ±0.05: S_n = ±0.05 exactly enough (c2·0 + x4).
    for (double sign : {1.0, -1.0}) {
        const State x{0, 0, 0, sign * 0.05, 0, 0};
        const ControlOutput out = Hrsmc(p).compute(x, pl->dynamics(x));
        QCOMPARE(out.surfaces.Sn, sign * 0.05);
        const double D = std::abs(p.lambda[0]) * p.dbar[0] + p.dbar[1];  // 1.826·0.2 + 0.2
        HSMC_COMPARE_NEAR(out.lumpedBound, D, 1e-15);
        const double expected = -D * sign * factor / out.denominator;
        HSMC_COMPARE_NEAR(out.uMismatch, expected, 1e-12,
                          QString("u_mismatch = %1, expected %2").arg(out.uMismatch).arg(expected));
    }
}

void TestSlidingModeController::invalidParams()
{
    const auto pl = makePlant("pendubot");
    ControllerParams bad = paperParams(*pl);
    bad.c[1] = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Hrsmc{bad});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeController("hrfsmc", bad, *pl));
    try {
        (void)makeController("hrsmc", bad, *pl);
        QFAIL("accepted c2 < 0");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(QString(e.what()).contains("c2"), e.what());
    }
    // setParams refuses and leaves the controller as it was.
    Hrfsmc ctl(paperParams(*pl));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ctl.setParams(bad));
    QCOMPARE(ctl.params().c[1], 7.346);
    ControllerParams edited = paperParams(*pl);
    edited.k = 10.0;
    ctl.setParams(edited);
    QCOMPARE(ctl.params().k, 10.0);
}

void TestSlidingModeController::factoryAndMemory()
{
    const auto pl = makePlant("cart-double-pendulum");
    const ControllerParams p = paperParams(*pl, 5.0);
    const auto a = makeController("hrsmc", p, *pl);
    const auto b = makeController("hrfsmc", p, *pl);
    QCOMPARE(a->id(), std::string_view("hrsmc"));
    QCOMPARE(b->id(), std::string_view("hrfsmc"));
    QCOMPARE(a->displayName(), std::string_view("HRSMC"));
    QCOMPARE(b->displayName(), std::string_view("HRFSMC"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeController("pid", p, *pl));
    // HRSMC's gain is constant; HRFSMC's is the fuzzy eta(S_n).
    QCOMPARE(a->switchingGain(0.3), p.eta);
    QCOMPARE(b->switchingGain(0.3), FuzzyGain::eta(p.fuzzy, p.sScale, 0.3));
    // A law without memory: the simulator's step() is compute(), and leaves the memory alone.
    const State x{-0.1, 0, 0.1, 0, 0.1, 0};
    ControllerMemory memory;
    memory.v[0] = 0.5;
    const ControllerMemory before = memory;
    QCOMPARE(b->step(x, pl->dynamics(x), memory, 1e-3).u, b->compute(x, pl->dynamics(x)).u);
    QVERIFY(memory == before);
    QCOMPARE(a->memorySize(), 0);
    QCOMPARE(b->memorySize(), 0);
}

QTEST_APPLESS_MAIN(TestSlidingModeController)
#include "tst_slidingmodecontroller.moc"
