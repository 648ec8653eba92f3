// SPDX-License-Identifier: MIT
// HRFSMC's fuzzy switching gain (SPEC §3, Table 1, eq. 17) against its definition and hand-worked
// values: seven triangles reaching their neighbours' peaks, shoulders beyond the end peaks,
// centre-average defuzzification eta = k1 Σ β_j y_j / Σ β_j.
#include "CoreTestTypes.h"
#include "Near.h"
#include "control/FuzzyGain.h"
#include "control/SlidingModeController.h"  // sgn, sat

#include <QtTest>

#include <cmath>

using namespace hsmc::core;

namespace {
FuzzyParams withPeaks(const FuzzyArray& peaks, const FuzzyArray& centres = FuzzyParams{}.centres, double k1 = 1.0)
{
    FuzzyParams f;
    f.peaks = peaks;
    f.centres = centres;
    f.k1 = k1;
    return f;
}
// Evenly halved inner sets: P = (−1, −0.5, −0.25, 0, 0.25, 0.5, 1).
const FuzzyArray kHalved{-1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0};
// Asymmetric, with the zero set moved off 0: P2 = (−2, −1, −0.5, 0.2, 0.4, 0.8, 1.6).
const FuzzyArray kAsymmetric{-2.0, -1.0, -0.5, 0.2, 0.4, 0.8, 1.6};
const FuzzyArray kAsymCentres{3.0, 2.0, 1.0, 0.0, 0.5, 1.5, 2.5};
}  // namespace

class TestFuzzyGain : public QObject {
    Q_OBJECT
private slots:
    void membershipsPartitionUnity_data();
    void membershipsPartitionUnity();
    void membershipAtPeaks_data();
    void membershipAtPeaks();
    void etaZeroAtOrigin();
    void defaultsAreScaledSaturation_data();
    void defaultsAreScaledSaturation();
    void handWorkedTable_data();
    void handWorkedTable();
    void handWorkedMemberships();
    void shoulders_data();
    void shoulders();
};

void TestFuzzyGain::membershipsPartitionUnity_data()
{
    QTest::addColumn<FuzzyArray>("peaks");
    QTest::newRow("default (Table 1)") << FuzzyParams{}.peaks;
    QTest::newRow("halved inner sets") << kHalved;
    QTest::newRow("asymmetric") << kAsymmetric;
    QTest::newRow("narrow universe") << FuzzyArray{-0.01, -0.005, -0.001, 0.0, 0.002, 0.004, 0.01};
}

void TestFuzzyGain::membershipsPartitionUnity()
{
    // Neighbouring triangles meet at each other's peaks: on every z exactly the two sets whose
    // peaks bound z are active, with weights summing to 1 (SPEC §3).
    QFETCH(FuzzyArray, peaks);
    const FuzzyParams f = withPeaks(peaks);
    const double lo = peaks.front() - 1.0, hi = peaks.back() + 1.0;
    for (int k = 0; k <= 4000; ++k) {
        const double z = lo + (hi - lo) * k / 4000.0;
        const auto mu = FuzzyGain::memberships(f, z);
        double sum = 0.0;
        int active = 0, first = -1, lastActive = -1;
        for (int j = 0; j < kFuzzySets; ++j) {
            QVERIFY2(mu[j] >= 0.0 && mu[j] <= 1.0, qPrintable(QString("mu%1(%2) = %3").arg(j + 1).arg(z).arg(mu[j])));
            sum += mu[j];
            if (mu[j] > 0.0) {
                ++active;
                if (first < 0) first = j;
                lastActive = j;
            }
        }
        HSMC_COMPARE_NEAR(sum, 1.0, 1e-12, QString("sum at z = %1 is %2").arg(z).arg(sum, 0, 'g', 17));
        QVERIFY(active >= 1 && active <= 2);
        QVERIFY(lastActive - first <= 1);  // only neighbours overlap
    }
}

void TestFuzzyGain::membershipAtPeaks_data()
{
    QTest::addColumn<FuzzyArray>("peaks");
    QTest::newRow("default") << FuzzyParams{}.peaks;
    QTest::newRow("asymmetric") << kAsymmetric;
}

void TestFuzzyGain::membershipAtPeaks()
{
    QFETCH(FuzzyArray, peaks);
    const FuzzyParams f = withPeaks(peaks);
    for (int j = 0; j < kFuzzySets; ++j) {
        const auto mu = FuzzyGain::memberships(f, peaks[j]);
        for (int i = 0; i < kFuzzySets; ++i) QCOMPARE(mu[i], i == j ? 1.0 : 0.0);
    }
}

void TestFuzzyGain::etaZeroAtOrigin()
{
    // SPEC eq. 19: the rule "S_n is D" gives 0, so eta(0) = 0 for every k1 and S_scale.
    for (double k1 : {0.01, 1.0, 5.0})
        for (double sScale : {0.001, 1.0, 3.0}) {
            FuzzyParams f;
            f.k1 = k1;
            QCOMPARE(FuzzyGain::eta(f, sScale, 0.0), 0.0);
        }
}

void TestFuzzyGain::defaultsAreScaledSaturation_data()
{
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("sScale");
    QTest::newRow("k1 = 0.01, S_scale = 1 (paper)") << 0.01 << 1.0;
    QTest::newRow("k1 = 5, S_scale = 1 (paper)") << 5.0 << 1.0;
    QTest::newRow("k1 = 5, S_scale = 0.001") << 5.0 << 0.001;
    QTest::newRow("k1 = 0.7, S_scale = 2.5") << 0.7 << 2.5;
}

void TestFuzzyGain::defaultsAreScaledSaturation()
{
    // With the default breakpoints the centres equal |peaks|, so the centre average is the
    // linear interpolation of |z| and eta(S) sgn(S) = k1 sat(S / S_scale) exactly (SPEC §3).
    QFETCH(double, k1);
    QFETCH(double, sScale);
    FuzzyParams f;
    f.k1 = k1;
    for (int k = -3000; k <= 3000; ++k) {
        const double S = sScale * k / 1000.0;  // z from −3 to 3: inside and beyond the universe
        const double lhs = FuzzyGain::eta(f, sScale, S) * sgn(S);
        const double rhs = k1 * sat(S / sScale);
        HSMC_COMPARE_NEAR(
            lhs, rhs, 1e-12 * k1,
            QString("S = %1: eta·sgn = %2, k1·sat = %3").arg(S).arg(lhs, 0, 'g', 17).arg(rhs, 0, 'g', 17));
    }
}

void TestFuzzyGain::handWorkedTable_data()
{
    QTest::addColumn<FuzzyArray>("peaks");
    QTest::addColumn<FuzzyArray>("centres");
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("sScale");
    QTest::addColumn<double>("Sn");
    QTest::addColumn<double>("expected");
    const FuzzyArray Y = FuzzyParams{}.centres;  // (1, .667, .333, 0, .333, .667, 1)

    // Halved peaks P = (−1, −.5, −.25, 0, .25, .5, 1), default centres, k1 = 1, S_scale = 1.
    // z = 0.125 lies halfway in [0, 0.25]: β4 = β5 = 0.5 → 0.5·0 + 0.5·0.333 = 0.1665.
    QTest::newRow("halved z=0.125") << kHalved << Y << 1.0 << 1.0 << 0.125 << 0.1665;
    // z = 0.375 halfway in [0.25, 0.5]: 0.5·0.333 + 0.5·0.667 = 0.5.
    QTest::newRow("halved z=0.375") << kHalved << Y << 1.0 << 1.0 << 0.375 << 0.5;
    // z = 0.75 halfway in [0.5, 1]: 0.5·0.667 + 0.5·1 = 0.8335 (the default curve would give 0.75).
    QTest::newRow("halved z=0.75") << kHalved << Y << 1.0 << 1.0 << 0.75 << 0.8335;
    // z = 0.9 in [0.5, 1]: w = 0.4/0.5 = 0.8 → 0.2·0.667 + 0.8·1 = 0.9334.
    QTest::newRow("halved z=0.9") << kHalved << Y << 1.0 << 1.0 << 0.9 << 0.9334;
    // z = −0.3 in [−0.5, −0.25]: w = 0.2/0.25 = 0.8 → β2 = 0.2, β3 = 0.8 → 0.1334 + 0.2664 = 0.3998.
    QTest::newRow("halved z=-0.3") << kHalved << Y << 1.0 << 1.0 << -0.3 << 0.3998;
    // k1 = 5, S_scale = 2, S_n = 0.75 → z = 0.375 → 5 · 0.5 = 2.5.
    QTest::newRow("halved k1=5 scale=2") << kHalved << Y << 5.0 << 2.0 << 0.75 << 2.5;

    // Asymmetric P2 = (−2, −1, −.5, .2, .4, .8, 1.6), Y2 = (3, 2, 1, 0, .5, 1.5, 2.5), k1 = 2.
    // z = 0 in [−0.5, 0.2]: w = 0.5/0.7 = 5/7 → β3 = 2/7, β4 = 5/7 → 2/7·1 = 2/7; ×2 = 4/7.
    // (Moving the zero set's peak off 0 breaks eta(0) = 0.)
    QTest::newRow("asym z=0") << kAsymmetric << kAsymCentres << 2.0 << 1.0 << 0.0 << 4.0 / 7.0;
    // z = 0.3 halfway in [0.2, 0.4]: 0.5·0 + 0.5·0.5 = 0.25; ×2 = 0.5.
    QTest::newRow("asym z=0.3") << kAsymmetric << kAsymCentres << 2.0 << 1.0 << 0.3 << 0.5;
    // z = 1.2 halfway in [0.8, 1.6]: 0.5·1.5 + 0.5·2.5 = 2; ×2 = 4.
    QTest::newRow("asym z=1.2") << kAsymmetric << kAsymCentres << 2.0 << 1.0 << 1.2 << 4.0;
    // z = −1.5 halfway in [−2, −1]: 0.5·3 + 0.5·2 = 2.5; ×2 = 5.
    QTest::newRow("asym z=-1.5") << kAsymmetric << kAsymCentres << 2.0 << 1.0 << -1.5 << 5.0;
    // S_scale = 0.5, S_n = −0.5 → z = −1: the peak of B → y2 = 2; ×2 = 4.
    QTest::newRow("asym scaled onto a peak") << kAsymmetric << kAsymCentres << 2.0 << 0.5 << -0.5 << 4.0;
    // Beyond the end peaks: the shoulders A (z ≤ −2) and G (z ≥ 1.6) alone.
    QTest::newRow("asym z=-3 shoulder") << kAsymmetric << kAsymCentres << 2.0 << 1.0 << -3.0 << 6.0;
    QTest::newRow("asym z=5 shoulder") << kAsymmetric << kAsymCentres << 2.0 << 1.0 << 5.0 << 5.0;
}

void TestFuzzyGain::handWorkedTable()
{
    QFETCH(FuzzyArray, peaks);
    QFETCH(FuzzyArray, centres);
    QFETCH(double, k1);
    QFETCH(double, sScale);
    QFETCH(double, Sn);
    QFETCH(double, expected);
    const double eta = FuzzyGain::eta(withPeaks(peaks, centres, k1), sScale, Sn);
    HSMC_COMPARE_NEAR(eta, expected, 1e-12,
                      QString("eta = %1, worked by hand: %2").arg(eta, 0, 'g', 17).arg(expected, 0, 'g', 17));
}

void TestFuzzyGain::handWorkedMemberships()
{
    // P2 at z = 0: β = (0, 0, 2/7, 5/7, 0, 0, 0) (see the table above).
    const auto mu = FuzzyGain::memberships(withPeaks(kAsymmetric), 0.0);
    const double expected[] = {0, 0, 2.0 / 7.0, 5.0 / 7.0, 0, 0, 0};
    for (int j = 0; j < kFuzzySets; ++j) HSMC_COMPARE_NEAR(mu[j], expected[j], 1e-15);
    // Default peaks at z = 0.5: halfway between 0.333 and 0.667 → β5 = β6 = 0.5.
    const auto mu2 = FuzzyGain::memberships(FuzzyParams{}, 0.5);
    QVERIFY(std::abs(mu2[4] - 0.5) < 1e-12 && std::abs(mu2[5] - 0.5) < 1e-12);
}

void TestFuzzyGain::shoulders_data()
{
    QTest::addColumn<double>("z");
    QTest::addColumn<int>("set");
    QTest::newRow("z = 1 (peak of G)") << 1.0 << 6;
    QTest::newRow("z = 1.5") << 1.5 << 6;
    QTest::newRow("z = 1e6") << 1e6 << 6;
    QTest::newRow("z = -1 (peak of A)") << -1.0 << 0;
    QTest::newRow("z = -10") << -10.0 << 0;
}

void TestFuzzyGain::shoulders()
{
    // A and G are shoulders: membership 1 beyond −1 and +1, so eta saturates at k1·y.
    QFETCH(double, z);
    QFETCH(int, set);
    FuzzyParams f;
    f.k1 = 5.0;
    const auto mu = FuzzyGain::memberships(f, z);
    for (int j = 0; j < kFuzzySets; ++j) QCOMPARE(mu[j], j == set ? 1.0 : 0.0);
    QCOMPARE(FuzzyGain::eta(f, 1.0, z), 5.0);
}

QTEST_APPLESS_MAIN(TestFuzzyGain)
#include "tst_fuzzygain.moc"
