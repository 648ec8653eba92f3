// SPDX-License-Identifier: MIT
// The hierarchical surfaces (SPEC §2, eqs. 3 and 7): s_i, the layered recursion S_i, and the
// closed form S_n = Σ alpha_i s_i with alpha_i = Π_{j=i}^{n−1} lambda_j.
#include "CoreTestTypes.h"
#include "Near.h"
#include "control/HierarchicalSurfaces.h"

#include <QtTest>

#include <cmath>

using namespace hsmc::core;

namespace {
ControllerParams params(int n, SubVec c, std::array<double, kMaxSubsystems - 1> lambda)
{
    ControllerParams p;
    p.n = n;
    p.c = c;
    p.lambda = lambda;
    return p;
}
}  // namespace

class TestHierarchicalSurfaces : public QObject {
    Q_OBJECT
private slots:
    void alphaProducts_data();
    void alphaProducts();
    void surfaces_data();
    void surfaces();
};

void TestHierarchicalSurfaces::alphaProducts_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<SubVec>("lambda");
    QTest::addColumn<SubVec>("alpha");
    QTest::newRow("n = 1: alpha_1 = 1") << 1 << SubVec{} << SubVec{1, 0, 0};
    // Pendubot paper: alpha = (lambda1, 1).
    QTest::newRow("n = 2 (Pendubot paper)") << 2 << SubVec{1.826, 0, 0} << SubVec{1.826, 1, 0};
    // Cart paper: alpha = (lambda1·lambda2, lambda2, 1) = (0.819·0.317, 0.317, 1) = (0.259623, 0.317, 1).
    QTest::newRow("n = 3 (cart paper)") << 3 << SubVec{0.819, 0.317, 0} << SubVec{0.259623, 0.317, 1};
    // Negative weights: (−2)(0.5) = −1.
    QTest::newRow("n = 3, negative lambda") << 3 << SubVec{-2.0, 0.5, 0} << SubVec{-1.0, 0.5, 1};
    // Three layers: alpha = (lambda1·lambda2·lambda3, lambda2·lambda3, lambda3, 1) = (2·0.5·3, 0.5·3, 3, 1).
    QTest::newRow("n = 4, three layers") << 4 << SubVec{2.0, 0.5, 3.0, 0} << SubVec{3.0, 1.5, 3.0, 1};
}

void TestHierarchicalSurfaces::alphaProducts()
{
    QFETCH(int, n);
    QFETCH(SubVec, lambda);
    QFETCH(SubVec, alpha);
    const SubVec a = HierarchicalSurfaces::alpha(params(n, {1, 1, 1, 1}, {lambda[0], lambda[1], lambda[2]}));
    for (int i = 0; i < kMaxSubsystems; ++i)
        HSMC_COMPARE_NEAR(a[i], alpha[i], 1e-15, QString("alpha%1 = %2").arg(i + 1).arg(a[i], 0, 'g', 17));
}

void TestHierarchicalSurfaces::surfaces_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<SubVec>("c");
    QTest::addColumn<SubVec>("lambda");
    QTest::addColumn<State>("x");
    QTest::newRow("n = 2, paper gains, paper x0")
        << 2 << SubVec{5.807, 7.346, 0} << SubVec{1.826, 0, 0} << State{0.1, 0.1, -0.1, -0.2, 0, 0};
    QTest::newRow("n = 3, paper gains, paper x0")
        << 3 << SubVec{7.317, 3.876, 1.956} << SubVec{0.819, 0.317, 0} << State{-0.1, 0, 0.1, 0, 0.1, 0};
    QTest::newRow("n = 3, negative lambda, large x")
        << 3 << SubVec{2, 0.5, 9} << SubVec{-1.5, 4.0, 0} << State{1.2, -3.0, 0.7, 2.5, -4.0, 0.3};
    QTest::newRow("n = 4, three layers, large x") << 4 << SubVec{2, 0.5, 9, 1.5} << SubVec{-1.5, 4.0, 0.25, 0}
                                                  << State{1.2, -3.0, 0.7, 2.5, -4.0, 0.3, 0.6, -0.8};
    QTest::newRow("n = 1") << 1 << SubVec{3, 0, 0} << SubVec{} << State{0.5, -0.25, 0, 0, 0, 0};
    QTest::newRow("x = 0") << 3 << SubVec{7.317, 3.876, 1.956} << SubVec{0.819, 0.317, 0} << State{};
}

void TestHierarchicalSurfaces::surfaces()
{
    QFETCH(int, n);
    QFETCH(SubVec, c);
    QFETCH(SubVec, lambda);
    QFETCH(State, x);
    const ControllerParams p = params(n, c, {lambda[0], lambda[1], lambda[2]});
    const SurfaceValues v = HierarchicalSurfaces::evaluate(p, x);
    // eq. 3: s_i = c_i x_{2i−1} + x_{2i}.
    SubVec s{};
    for (int i = 0; i < n; ++i) {
        s[i] = c[i] * x[2 * i] + x[2 * i + 1];
        QCOMPARE(v.s[i], s[i]);
    }
    // eq. 7: S_1 = s_1, S_i = lambda_{i−1} S_{i−1} + s_i.
    double S = s[0];
    QCOMPARE(v.layers[0], S);
    for (int i = 1; i < n; ++i) {
        S = lambda[i - 1] * S + s[i];
        HSMC_COMPARE_NEAR(v.layers[i], S, 1e-14 * (1 + std::abs(S)));
    }
    QCOMPARE(v.Sn, v.layers[n - 1]);
    // Closed form: S_n = Σ alpha_i s_i, alpha_i = Π_{j ≥ i} lambda_j.
    double closed = 0.0;
    for (int i = 0; i < n; ++i) {
        double alpha = 1.0;
        for (int j = i; j < n - 1; ++j) alpha *= lambda[j];
        HSMC_COMPARE_NEAR(v.alpha[i], alpha, 1e-15 * std::abs(alpha));
        closed += alpha * s[i];
    }
    HSMC_COMPARE_NEAR(v.Sn, closed, 1e-13 * (1 + std::abs(closed)),
                      QString("S_n = %1, Σ alpha s = %2").arg(v.Sn, 0, 'g', 17).arg(closed, 0, 'g', 17));
    if (x == State{}) QCOMPARE(v.Sn, 0.0);
}

QTEST_APPLESS_MAIN(TestHierarchicalSurfaces)
#include "tst_hierarchicalsurfaces.moc"
