// SPDX-License-Identifier: MIT
// The study's statistics against textbook and hand-worked values: Wilson score intervals,
// McNemar's exact test, the Wilcoxon signed-rank test (exact and normal) and type-7 quantiles,
// and a summary of hand-made results.
#include "Near.h"
#include "study/StudyStats.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <vector>

using namespace hsmc;

class TestStudyStats : public QObject {
    Q_OBJECT
private slots:
    void wilson_data();
    void wilson();
    void mcnemarExact();
    void mcnemarNoDiscordantPairs();
    void wilcoxonExactHandWorked();
    void wilcoxonTiesUseTheNormalFormula();
    void wilcoxonLargeN();
    void wilcoxonDropsZerosAndNaN();
    void quantileType7_data();
    void quantileType7();
    void quantileOfNothing();
    void summary();
};

void TestStudyStats::wilson_data()
{
    QTest::addColumn<int>("successes");
    QTest::addColumn<int>("n");
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    // Wilson (1927); the 8/10 and 0/10 rows are the values of Newcombe (1998), Table I style,
    // worked by hand: z = 1.95996, centre (p + z²/2n)/(1 + z²/n), half-width as in the formula.
    QTest::newRow("8 of 10") << 8 << 10 << 0.4902 << 0.9433;
    QTest::newRow("0 of 10") << 0 << 10 << 0.0 << 0.2775;
    QTest::newRow("10 of 10") << 10 << 10 << 0.7225 << 1.0;  // the mirror of 0 of 10
    QTest::newRow("none run") << 0 << 0 << 0.0 << 1.0;
}

void TestStudyStats::wilson()
{
    QFETCH(int, successes);
    QFETCH(int, n);
    QFETCH(double, lo);
    QFETCH(double, hi);
    const core::Interval w = core::wilsonInterval(successes, n);
    HSMC_COMPARE_NEAR(w.lo, lo, 5e-5);
    HSMC_COMPARE_NEAR(w.hi, hi, 5e-5);
}

void TestStudyStats::mcnemarExact()
{
    // b = 1 pair where only A succeeded, c = 9 where only B did, 5 concordant pairs of each kind.
    // Exact: 2·P(Bin(10, ½) ≤ 1) = 2·(1 + 10)/1024 = 0.021484375.
    std::vector<bool> a, b;
    auto add = [&](bool x, bool y, int times) {
        for (int i = 0; i < times; ++i) {
            a.push_back(x);
            b.push_back(y);
        }
    };
    add(true, false, 1);
    add(false, true, 9);
    add(true, true, 5);
    add(false, false, 5);
    const auto a2 = std::make_unique<bool[]>(a.size()), b2 = std::make_unique<bool[]>(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        a2[i] = a[i];
        b2[i] = b[i];
    }
    const core::McNemarTest t = core::mcnemar({a2.get(), a.size()}, {b2.get(), b.size()});
    QCOMPARE(t.onlyA, std::size_t{1});
    QCOMPARE(t.onlyB, std::size_t{9});
    HSMC_COMPARE_NEAR(t.pValue, 22.0 / 1024.0, 1e-12);
    HSMC_COMPARE_NEAR(t.pValue, 0.02148, 5e-6);
}

void TestStudyStats::mcnemarNoDiscordantPairs()
{
    const bool a[] = {true, false, true};
    const core::McNemarTest t = core::mcnemar(a, a);
    QCOMPARE(t.onlyA + t.onlyB, std::size_t{0});
    QCOMPARE(t.pValue, 1.0);
}

void TestStudyStats::wilcoxonExactHandWorked()
{
    // Hollander & Wolfe (1973), p. 29 (Hamilton depression scale before x and after y; the example
    // of R's wilcox.test): d = x − y has two negative entries, of ranks 2 and 3 among the nine |d|
    // (no ties). Published: V = W+ = 40, one-sided p = 0.01953, so two-sided 0.03906. By hand:
    // W− = 5; the subsets of {1..9} with sum ≤ 5 are {}, {1}, …, {5}, {1,2}, {1,3}, {1,4}, {2,3}:
    // 10 of 2^9 = 512 sign patterns, p = 2·10/512 = 0.0390625.
    const double x[] = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
    const double y[] = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
    std::vector<double> hw;
    for (std::size_t i = 0; i < 9; ++i) hw.push_back(x[i] - y[i]);
    const core::WilcoxonTest h = core::wilcoxonSignedRank(hw);
    QCOMPARE(h.n, std::size_t{9});
    QCOMPARE(h.wPlus, 40.0);
    HSMC_COMPARE_NEAR(h.pValue, 0.03906, 5e-6);
    HSMC_COMPARE_NEAR(h.pValue, 20.0 / 512.0, 1e-15);
    // d = +1, −2, +3, +4, +5, +6: ranks 1..6, W+ = 1 + 3 + 4 + 5 + 6 = 19 (W− = 2). Under H0 every
    // one of the 2^6 = 64 sign patterns is equally likely; W− ≤ 2 for the subsets {}, {1}, {2} of
    // the ranks: P(W+ ≥ 19) = 3/64, two-sided p = 6/64 = 0.09375.
    const double d[] = {1.0, -2.0, 3.0, 4.0, 5.0, 6.0};
    const core::WilcoxonTest t = core::wilcoxonSignedRank(d);
    QCOMPARE(t.n, std::size_t{6});
    QCOMPARE(t.wPlus, 19.0);
    HSMC_COMPARE_NEAR(t.pValue, 6.0 / 64.0, 1e-12);
    // All ten positive: only one pattern of 1024 has W+ = 55, two-sided p = 2/1024.
    const double all[] = {0.3, 0.1, 0.2, 0.5, 0.4, 0.7, 0.6, 0.9, 0.8, 1.0};
    const core::WilcoxonTest u = core::wilcoxonSignedRank(all);
    QCOMPARE(u.wPlus, 55.0);
    HSMC_COMPARE_NEAR(u.pValue, 2.0 / 1024.0, 1e-15);
}

void TestStudyStats::wilcoxonTiesUseTheNormalFormula()
{
    // The textbook example of the Wilcoxon signed-rank test on Wikipedia ("Wilcoxon signed-rank
    // test", Example): ten pairs, differences 15, −7, 5, 20, 0, −9, 17, −12, 5, −10. The zero is
    // dropped (n = 9); |d| = 5, 5 tie at rank 1.5. Published: W = ΣsgnR = 9, so W+ = (45 + 9)/2
    // = 27. By hand: mean 9·10/4 = 22.5, variance 9·10·19/24 − (2³ − 2)/48 = 71.125,
    // z = (|27 − 22.5| − 0.5)/√71.125 = 0.474295, two-sided p = 2·(1 − Φ(z)) = 0.635289.
    const double d[] = {15, -7, 5, 20, 0, -9, 17, -12, 5, -10};
    const core::WilcoxonTest t = core::wilcoxonSignedRank(d);
    QCOMPARE(t.n, std::size_t{9});
    QCOMPARE(t.wPlus, 27.0);
    HSMC_COMPARE_NEAR(t.pValue, 0.635289, 2e-6);
}

void TestStudyStats::wilcoxonLargeN()
{
    // d_i = i for i = 11..30 and −i for i = 1..10 (n = 30 > 25: normal formula). W+ = Σ11..30
    // = 465 − 55 = 410; mean 30·31/4 = 232.5; variance 30·31·61/24 = 2363.75 (no ties);
    // z = (177.5 − 0.5)/√2363.75 = 3.640596; p = 2·(1 − Φ(z)) = 2.72008e-4.
    std::vector<double> d;
    for (int i = 1; i <= 30; ++i) d.push_back(i <= 10 ? -i : i);
    const core::WilcoxonTest t = core::wilcoxonSignedRank(d);
    QCOMPARE(t.n, std::size_t{30});
    QCOMPARE(t.wPlus, 410.0);
    HSMC_COMPARE_NEAR(t.pValue, 2.72008e-4, 1e-8);
}

void TestStudyStats::wilcoxonDropsZerosAndNaN()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double d[] = {0.0, nan, 1.0, -2.0, 3.0, 4.0, 5.0, 6.0, 0.0};
    const core::WilcoxonTest t = core::wilcoxonSignedRank(d);
    QCOMPARE(t.n, std::size_t{6});
    HSMC_COMPARE_NEAR(t.pValue, 6.0 / 64.0, 1e-12);
    const double none[] = {0.0, nan};
    QCOMPARE(core::wilcoxonSignedRank(none).pValue, 1.0);
}

void TestStudyStats::quantileType7_data()
{
    QTest::addColumn<double>("q");
    QTest::addColumn<double>("expected");
    // Hyndman & Fan (1996) type 7 (R's default) on {1, 2, 3, 4}: h = 3q, x[⌊h⌋] + frac(h)·step.
    QTest::newRow("min") << 0.0 << 1.0;
    QTest::newRow("q25") << 0.25 << 1.75;
    QTest::newRow("median") << 0.5 << 2.5;
    QTest::newRow("q75") << 0.75 << 3.25;
    QTest::newRow("max") << 1.0 << 4.0;
}

void TestStudyStats::quantileType7()
{
    QFETCH(double, q);
    QFETCH(double, expected);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double v[] = {4.0, nan, 2.0, 1.0, 3.0};  // any order; the NaN is not a value
    HSMC_COMPARE_NEAR(core::quantile(v, q), expected, 1e-15);
}

void TestStudyStats::quantileOfNothing()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double v[] = {nan};
    QVERIFY(std::isnan(core::quantile(v, 0.5)));
    QVERIFY(std::isnan(core::quantile({}, 0.5)));
    const double one[] = {1.0, 2.0};
    QVERIFY(std::isnan(core::quantile(one, 1.5)));  // not a quantile: no silent clamp
}

void TestStudyStats::summary()
{
    // Ten cells: lane 0 succeeds in 8, lane 1 in 10; lane 1's settling time is 1 s shorter
    // everywhere, so every difference is −1 (all ties at one |d|: W+ = 0, normal formula).
    std::vector<core::CellResult> results;
    for (std::size_t i = 0; i < 10; ++i) {
        core::CellResult c;
        c.index = i;
        core::LaneOutcome a, b;
        a.success = i >= 2;
        b.success = true;
        a.settlingTime = 2.0 + static_cast<double>(i);
        b.settlingTime = a.settlingTime - 1.0;
        a.iae = b.iae = 1.0;
        c.lanes = {a, b};
        results.push_back(c);
    }
    const core::StudySummary s = core::summarise(results);
    QCOMPARE(s.cells, std::size_t{10});
    QCOMPARE(s.success.size(), std::size_t{2});
    QCOMPARE(s.success[0].successes, std::size_t{8});
    QCOMPARE(s.success[1].successes, std::size_t{10});
    HSMC_COMPARE_NEAR(s.success[0].wilson95.lo, 0.4902, 5e-5);
    QCOMPARE(s.successTest.onlyB, std::size_t{2});
    HSMC_COMPARE_NEAR(s.successTest.pValue, 0.5, 1e-12);  // 2·P(Bin(2, ½) ≤ 0) = 2/4
    QCOMPARE(s.metrics.size(), std::size_t{5});
    const core::MetricSummary& settle = s.metrics[0];
    QCOMPARE(settle.metric, core::StudyMetric::SettlingTime);
    // Lane 0's settling times 2..11: type-7 median (6 + 7)/2, q25 = 2 + 9·0.25 = 4.25.
    HSMC_COMPARE_NEAR(settle.lanes[0].median, 6.5, 1e-12);
    HSMC_COMPARE_NEAR(settle.lanes[0].q25, 4.25, 1e-12);
    HSMC_COMPARE_NEAR(settle.difference.median, -1.0, 1e-12);
    QCOMPARE(settle.test.n, std::size_t{10});
    QCOMPARE(settle.test.wPlus, 0.0);
    // Ten tied ranks of 5.5: variance 10·11·21/24 − (1000 − 10)/48 = 96.25 − 20.625 = 75.625,
    // z = (27.5 − 0.5)/√75.625 = 3.10478, p = 2·(1 − Φ(z)) = 0.0019042.
    HSMC_COMPARE_NEAR(settle.test.pValue, 0.0019042, 1e-7);
    // IAE is the same in both lanes: every difference is zero and dropped.
    QCOMPARE(s.metrics[1].test.n, std::size_t{0});
    QCOMPARE(s.metrics[1].test.pValue, 1.0);
}

QTEST_APPLESS_MAIN(TestStudyStats)
#include "tst_studystats.moc"
