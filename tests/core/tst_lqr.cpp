// SPDX-License-Identifier: MIT
// LQR (control/Riccati, control/Linearisation, control/Lqr): the Riccati solution against a closed
// form (the double integrator) and against a gain computed here by another method — Kleinman's
// iteration of Lyapunov equations from a stabilising start (Bass's gain) — on the Pendubot's and
// the cart double pendulum's linearisations, which this test makes itself from Plant::derivative.
// Refusals: an unstabilisable pair is reported, never answered with a bad gain.
#include "CoreTestTypes.h"
#include "Near.h"
#include "control/Lqr.h"
#include "control/Riccati.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <QtTest>

#include <cmath>

using namespace hsmc::core;

namespace {

// x' = A x + B u at upright from the full derivative (not from the core's linearisation): central
// differences with a step of 1e-5 (truncation ≈ 1e-10·|f'''|).
void linearise(const Plant& p, Eigen::MatrixXd& A, Eigen::VectorXd& B)
{
    const int N = p.states();
    const double h = 1e-5;
    A.setZero(N, N);
    B.setZero(N);
    State dPlus{}, dMinus{};
    for (int j = 0; j < N; ++j) {
        State xp{}, xm{};
        xp[j] = h;
        xm[j] = -h;
        p.derivative(xp, 0.0, SubVec{}, dPlus);
        p.derivative(xm, 0.0, SubVec{}, dMinus);
        for (int i = 0; i < N; ++i) A(i, j) = (dPlus[i] - dMinus[i]) / (2 * h);
    }
    // u enters linearly: B = (dx/dt(0, u = 1) − dx/dt(0, u = −1)) / 2.
    p.derivative(State{}, 1.0, SubVec{}, dPlus);
    p.derivative(State{}, -1.0, SubVec{}, dMinus);
    for (int i = 0; i < N; ++i) B(i) = (dPlus[i] - dMinus[i]) / 2.0;
}

// P with Acᵀ P + P Ac + M = 0, by the Kronecker form (I ⊗ Acᵀ + Acᵀ ⊗ I) vec(P) = −vec(M).
Eigen::MatrixXd lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& M)
{
    const Eigen::Index N = Ac.rows();
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(N, N);
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(N * N, N * N);
    for (Eigen::Index i = 0; i < N; ++i)
        for (Eigen::Index j = 0; j < N; ++j) {
            L.block(i * N, j * N, N, N) += I(i, j) * Ac.transpose();
            L.block(i * N, j * N, N, N) += Ac.transpose()(i, j) * I;
        }
    const Eigen::VectorXd vecM = Eigen::Map<const Eigen::VectorXd>(M.data(), N * N);
    const Eigen::VectorXd vecP = L.fullPivLu().solve(-vecM);
    Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(vecP.data(), N, N);
    return 0.5 * (P + P.transpose());
}

double slowest(const Eigen::MatrixXd& M)
{
    return M.eigenvalues().real().maxCoeff();
}

// Kleinman (1968): from a stabilising K0, P_k solves (A − BK_k)ᵀP + P(A − BK_k) + Q + K_kᵀ R K_k = 0
// and K_{k+1} = R⁻¹BᵀP_k; K_k converges (quadratically) to the LQR gain. K0 by Bass's method:
// with beta > max |Re λ(A)|, Z solving −(A + βI)Z − Z(A + βI)ᵀ + 2BBᵀ = 0 gives a stabilising
// K0 = BᵀZ⁻¹: (A − BK0) Z + Z (A − BK0)ᵀ = −2βZ, so every pole has real part −β.
Eigen::RowVectorXd kleinman(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::MatrixXd& Q, double R)
{
    const Eigen::Index N = A.rows();
    // β just past the fastest mode keeps Z well conditioned (a large β makes Z tiny and K0 huge).
    const double beta = A.eigenvalues().real().cwiseAbs().maxCoeff() + 1.0;
    const Eigen::MatrixXd Ab = A + beta * Eigen::MatrixXd::Identity(N, N);
    // (−Ab) Z + Z (−Ab)ᵀ + 2BBᵀ = 0 is lyapunov()'s form with Acᵀ = −Ab.
    const Eigen::MatrixXd Z = lyapunov(-Ab.transpose(), 2.0 * B * B.transpose());
    Eigen::RowVectorXd K = B.transpose() * Z.inverse();
    if (!(slowest(A - B * K) < 0.0)) return {};  // the start is not stabilising: the caller fails
    for (int it = 0; it < 100; ++it) {
        const Eigen::MatrixXd P = lyapunov(A - B * K, Q + K.transpose() * R * K);
        const Eigen::RowVectorXd next = B.transpose() * P / R;
        const double change = (next - K).norm();
        K = next;
        if (change <= 1e-13 * K.norm()) break;
    }
    return K;
}

}  // namespace

class TestLqr : public QObject {
    Q_OBJECT
private slots:
    void doubleIntegratorClosedForm();
    void againstKleinman_data();
    void againstKleinman();
    void controllerIsMinusKx();
    void refusesUnstabilisable();
    void refusedWeightsKeepTheGain();
};

void TestLqr::doubleIntegratorClosedForm()
{
    // x'' = u, Q = diag(q1, q2), R = r: the Riccati equation's entries give by hand
    //   P12 = √(q1 r), P22 = √(r (q2 + 2 P12)), P11 = P12 P22 / r, K = [P12, P22] / r.
    // q1 = 4, q2 = 1, r = 1: P12 = 2, P22 = √5, P11 = 2√5, K = [2, √5].
    Eigen::MatrixXd A(2, 2);
    A << 0, 1, 0, 0;
    Eigen::VectorXd B(2);
    B << 0, 1;
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2, 2);
    Q(0, 0) = 4;
    Q(1, 1) = 1;
    const CareSolution s = Riccati::solve(A, B, Q, 1.0);
    HSMC_COMPARE_NEAR(s.X(0, 1), 2.0, 1e-12);
    HSMC_COMPARE_NEAR(s.X(1, 0), 2.0, 1e-12);
    HSMC_COMPARE_NEAR(s.X(1, 1), std::sqrt(5.0), 1e-12);
    HSMC_COMPARE_NEAR(s.X(0, 0), 2.0 * std::sqrt(5.0), 1e-12);
    HSMC_COMPARE_NEAR(s.K(0), 2.0, 1e-12);
    HSMC_COMPARE_NEAR(s.K(1), std::sqrt(5.0), 1e-12);
    // Closed loop s² + √5 s + 2: poles (−√5 ± √(5 − 8))/2, real part −√5/2.
    HSMC_COMPARE_NEAR(s.slowest, -std::sqrt(5.0) / 2.0, 1e-12);
    QVERIFY(s.residual < 1e-14);
    // r = 4: P12 = 4, P22 = √(4·9) = 6, K = [1, 1.5].
    const CareSolution t = Riccati::solve(A, B, Q, 4.0);
    HSMC_COMPARE_NEAR(t.K(0), 1.0, 1e-12);
    HSMC_COMPARE_NEAR(t.K(1), 1.5, 1e-12);
}

void TestLqr::againstKleinman_data()
{
    QTest::addColumn<QString>("plant");
    QTest::newRow("pendubot") << QStringLiteral("pendubot");
    QTest::newRow("cart double pendulum") << QStringLiteral("cart-double-pendulum");
}

void TestLqr::againstKleinman()
{
    QFETCH(QString, plant);
    const auto pl = makePlant(plant.toStdString());
    Eigen::MatrixXd A;
    Eigen::VectorXd B;
    linearise(*pl, A, B);
    QVERIFY2(slowest(A) > 0.5, "upright must be unstable, or the test proves little");
    const ControllerParams p = paperParams(*pl);
    const int N = pl->states();
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(N, N);
    for (int j = 0; j < N; ++j) Q(j, j) = p.lqr.q[j];
    const Eigen::RowVectorXd expected = kleinman(A, B, Q, p.lqr.r);
    QCOMPARE(expected.size(), static_cast<Eigen::Index>(N));

    const Lqr lqr(p, *pl);
    const Eigen::RowVectorXd got = lqr.solution().K;
    // The two linearisations differ by the finite differences' errors (≈ 1e-9 relative).
    for (int j = 0; j < N; ++j)
        HSMC_COMPARE_NEAR(got(j), expected(j), 1e-6 * expected.norm(), QStringLiteral("K%1").arg(j + 1));
    QVERIFY(lqr.solution().residual < 1e-10);
    QVERIFY(slowest(A - B * got) < 0.0);
    // The core's linearisation agrees with this one entry by entry.
    for (int i = 0; i < N; ++i) {
        HSMC_COMPARE_NEAR(lqr.linearisation().B(i), B(i), 1e-9 * B.norm());
        for (int j = 0; j < N; ++j) HSMC_COMPARE_NEAR(lqr.linearisation().A(i, j), A(i, j), 1e-6 * A.norm());
    }
}

void TestLqr::controllerIsMinusKx()
{
    const auto pl = makePlant("pendubot");
    const ControllerParams p = paperParams(*pl);
    const auto law = makeController("lqr", p, *pl);
    const auto& lqr = dynamic_cast<const Lqr&>(*law);
    const State x{0.1, -0.2, 0.05, 0.3, 0, 0};
    double u = 0.0;
    for (int j = 0; j < 4; ++j) u -= lqr.solution().K(j) * x[j];
    const ControlOutput out = law->compute(x, pl->dynamics(x));
    HSMC_COMPARE_NEAR(out.u, u, 1e-15);
    QVERIFY(!out.singular);
    // The surfaces for the plots are the hierarchy's: s_1 = c_1 x_1 + x_2.
    HSMC_COMPARE_NEAR(out.surfaces.s[0], p.c[0] * x[0] + x[1], 1e-15);
    QCOMPARE(law->memorySize(), 0);
}

void TestLqr::refusesUnstabilisable()
{
    // x1' = x1 (unstable), x2' = −x2 + u: the input never reaches x1.
    Eigen::MatrixXd A(2, 2);
    A << 1, 0, 0, -1;
    Eigen::VectorXd B(2);
    B << 0, 1;
    for (double q1 : {0.0, 1.0}) {
        Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
        Q(0, 0) = q1;
        try {
            (void)Riccati::solve(A, B, Q, 1.0);
            QFAIL("an unstabilisable pair got a gain");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).startsWith("LQR: "), e.what());
        }
    }
    // An undamped, unweighted and undriven oscillation: eigenvalues ±i on the axis.
    Eigen::MatrixXd Osc = Eigen::MatrixXd::Zero(3, 3);
    Osc(0, 1) = 1;
    Osc(1, 0) = -1;
    Eigen::VectorXd Bo = Eigen::VectorXd::Zero(3);
    Bo(2) = 1;
    Eigen::MatrixXd Qo = Eigen::MatrixXd::Zero(3, 3);
    Qo(2, 2) = 1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)Riccati::solve(Osc, Bo, Qo, 1.0));
}

void TestLqr::refusedWeightsKeepTheGain()
{
    const auto pl = makePlant("cart-double-pendulum");
    ControllerParams p = paperParams(*pl);
    Lqr lqr(p, *pl);
    const Eigen::RowVectorXd before = lqr.solution().K;
    ControllerParams bad = p;
    bad.lqr.r = 0.0;
    try {
        lqr.setParams(bad);
        QFAIL("R = 0 accepted");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(QString(e.what()).contains("lqr_r"), e.what());
    }
    QCOMPARE(lqr.solution().K, before);
    // A heavier input weight gives a smaller gain (less control effort), by the cost's monotonicity.
    ControllerParams heavier = p;
    heavier.lqr.r = 100.0;
    lqr.setParams(heavier);
    QVERIFY(lqr.solution().K.norm() < before.norm());
    QCOMPARE(lqr.params().lqr.r, 100.0);
}

QTEST_APPLESS_MAIN(TestLqr)
#include "tst_lqr.moc"
