// SPDX-License-Identifier: MIT
// core::sinCos (model/SinCos.h), the Pendubot's sine and cosine on both simulation paths, against
// long double sinl/cosl (64-bit significands, glibc's careful reduction: 11 bits more than a
// double, so "within 1 ulp of the double nearest to sinl" checks the stated bound), against the
// trigonometric identities and values known by hand, and its vector form against its scalar one
// bit for bit (what keeps the batch kernel's lanes equal to the scalar simulator).
#include "model/SinCos.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

using namespace hsmc::core;

namespace {
typedef double V2 __attribute__((vector_size(16)));
typedef long long I2 __attribute__((vector_size(16)));

// |got − ref| in units of the last place of the double nearest to ref (the spacing above it).
double ulps(double got, long double ref)
{
    const double r = std::abs(static_cast<double>(ref));
    const double ulp = r < std::numeric_limits<double>::min() ? std::numeric_limits<double>::denorm_min()
                                                              : std::nextafter(r, INFINITY) - r;
    return static_cast<double>(std::abs(static_cast<long double>(got) - ref) / ulp);
}

// The bound the header states for every finite argument, in ulps.
constexpr double kBoundUlps = 1.0;

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}
}  // namespace

class TestSinCos : public QObject {
    Q_OBJECT
private slots:
    void againstLongDouble_data()
    {
        QTest::addColumn<double>("x");
        const double pi = std::numbers::pi;
        QTest::newRow("0") << 0.0;
        QTest::newRow("pi/6") << pi / 6.0;
        QTest::newRow("-pi/6") << -pi / 6.0;
        QTest::newRow("pi/4") << pi / 4.0;
        QTest::newRow("pi/2") << pi / 2.0;
        QTest::newRow("-pi/2") << -pi / 2.0;
        QTest::newRow("pi") << pi;
        QTest::newRow("-pi") << -pi;
        QTest::newRow("3pi/2") << 3.0 * pi / 2.0;
        QTest::newRow("next above pi/2") << std::nextafter(pi / 2.0, 4.0);
        QTest::newRow("near 263205 pi/2") << 413441.44719405076;  // |x − kπ/2| ≈ 1e-11: cancellation
        QTest::newRow("1") << 1.0;
        QTest::newRow("-7.5") << -7.5;
        QTest::newRow("50") << 50.0;
        QTest::newRow("1e5") << 1e5;
        QTest::newRow("-1e5") << -1e5;
        QTest::newRow("last polynomial 2^19") << kReduceLimit;
        QTest::newRow("first careful 2^19 + ulp") << std::nextafter(kReduceLimit, INFINITY);
        QTest::newRow("1e10") << 1e10;
        QTest::newRow("1e22") << 1e22;
        QTest::newRow("1e300") << 1e300;
        QTest::newRow("-1e300") << -1e300;
        QTest::newRow("largest double") << std::numeric_limits<double>::max();
        QTest::newRow("2^-30") << 0x1p-30;
        QTest::newRow("smallest normal") << std::numeric_limits<double>::min();
        QTest::newRow("subnormal") << 0x1p-1060;
        QTest::newRow("-smallest subnormal") << -std::numeric_limits<double>::denorm_min();
    }
    void againstLongDouble()
    {
        QFETCH(double, x);
        double s, c;
        sinCos(x, s, c);
        const double es = ulps(s, sinl(static_cast<long double>(x)));
        const double ec = ulps(c, cosl(static_cast<long double>(x)));
        QVERIFY2(es <= kBoundUlps, qPrintable(QStringLiteral("sin %1: %2 ulp").arg(x, 0, 'g', 17).arg(es)));
        QVERIFY2(ec <= kBoundUlps, qPrintable(QStringLiteral("cos %1: %2 ulp").arg(x, 0, 'g', 17).arg(ec)));
    }

    // Values known without a library: sin(π/6) = 1/2, sin(π/2) = 1; π − fl(π) = 1.2246467991473532e-16
    // (the digits of π past the double), so sin(fl(π)) is that and cos(fl(π/2)) half of it.
    void handValues()
    {
        const double pi = std::numbers::pi;
        double s, c;
        sinCos(pi / 6.0, s, c);
        QVERIFY(std::abs(s - 0.5) <= 0x1p-53);
        QVERIFY(std::abs(c - std::sqrt(3.0) / 2.0) <= 0x1p-52);
        sinCos(-pi / 6.0, s, c);
        QVERIFY(std::abs(s + 0.5) <= 0x1p-53);
        sinCos(pi / 2.0, s, c);
        QCOMPARE(s, 1.0);
        QVERIFY(std::abs(c - 6.123233995736766e-17) <= 1e-32);
        sinCos(pi, s, c);
        QVERIFY(std::abs(s - 1.2246467991473532e-16) <= 1e-32);
        QCOMPARE(c, -1.0);
    }

    // sin keeps the sign of zero and is the identity on tiny arguments (subnormals included),
    // where sin x = x − x³/6 rounds to x; cos is 1 there.
    void zerosAndTiny()
    {
        double s, c;
        sinCos(-0.0, s, c);
        QVERIFY(s == 0.0 && std::signbit(s));
        QCOMPARE(c, 1.0);
        sinCos(0.0, s, c);
        QVERIFY(s == 0.0 && !std::signbit(s));
        QCOMPARE(c, 1.0);
        for (double x : {0x1p-28, -0x1p-40, std::numeric_limits<double>::min(), 0x1p-1060,
                         -std::numeric_limits<double>::denorm_min()}) {
            sinCos(x, s, c);
            QCOMPARE(s, x);
            QCOMPARE(c, 1.0);
        }
    }

    // Not a number in, not a number out (a run that diverged), no trap.
    void nonFinite()
    {
        for (double x : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
            double s, c;
            sinCos(x, s, c);
            QVERIFY(std::isnan(s));
            QVERIFY(std::isnan(c));
        }
    }

    // A sweep over the dynamics' range and over the whole polynomial range: the stated bound
    // against sinl/cosl, and sin² + cos² = 1 within 3 ulp of 1 (each value within 1 ulp, the
    // squares and the sum each rounding by half an ulp at most).
    void sweep_data()
    {
        QTest::addColumn<double>("lo");
        QTest::addColumn<double>("hi");
        QTest::newRow("[-50, 50]") << -50.0 << 50.0;
        QTest::newRow("[-2^19, 2^19]") << -kReduceLimit << kReduceLimit;
        QTest::newRow("[-1e-3, 1e-3]") << -1e-3 << 1e-3;
    }
    void sweep()
    {
        QFETCH(double, lo);
        QFETCH(double, hi);
        constexpr int n = 200000;
        double worst = 0.0, worstX = 0.0, worstPyth = 0.0;
        for (int i = 0; i <= n; ++i) {
            // A step that is no simple fraction of π, so the points fall everywhere in the quadrants.
            const double x = lo + (hi - lo) * (static_cast<double>(i) / n) * 0.9999999 + 1.2345e-7 * (hi - lo);
            double s, c;
            sinCos(x, s, c);
            const double e =
                std::max(ulps(s, sinl(static_cast<long double>(x))), ulps(c, cosl(static_cast<long double>(x))));
            if (e > worst) {
                worst = e;
                worstX = x;
            }
            worstPyth = std::max(worstPyth, std::abs((s * s + c * c) - 1.0));
        }
        QVERIFY2(worst <= kBoundUlps, qPrintable(QStringLiteral("%1 ulp at %2").arg(worst).arg(worstX, 0, 'g', 17)));
        QVERIFY2(worstPyth <= 3.0 * 0x1p-53, qPrintable(QString::number(worstPyth)));
    }

    // The vector form gives every lane the scalar form's bits, whichever lane, with the other lane
    // on the polynomial or the careful path.
    void vectorEqualsScalar()
    {
        const double xs[] = {0.0, -0.0,   0x1p-1060, 0.3,   -1.0,  2.5,  std::numbers::pi / 2.0, 49.9,
                             1e5, -4.2e5, 6e5,       1e300, -1e22, 1e-9, kReduceLimit,           -3.0};
        int compared = 0;
        for (double a : xs)
            for (double b : xs) {
                V2 v = {a, b}, vs, vc;
                sinCos<V2, I2>(v, vs, vc);
                double sa, ca, sb, cb;
                sinCos(a, sa, ca);
                sinCos(b, sb, cb);
                QVERIFY(sameBits(vs[0], sa) && sameBits(vc[0], ca));
                QVERIFY(sameBits(vs[1], sb) && sameBits(vc[1], cb));
                ++compared;
            }
        QCOMPARE(compared, 256);
    }
};

QTEST_APPLESS_MAIN(TestSinCos)
#include "tst_sincos.moc"
