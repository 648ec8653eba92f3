// SPDX-License-Identifier: MIT
// MetricsAccumulator on hand-made traces whose measures are known by construction.
// The trace is a ZOH record (SPEC §6): the values of row k hold over [t_k, t_{k+1}), so the
// integrals are rectangle sums of the row values times Ts (the last row starts a new interval
// that is not yet over, so it adds nothing).
#include "CoreTestTypes.h"
#include "Near.h"
#include "metrics/MetricsAccumulator.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace hsmc::core;

namespace {
constexpr double kTs = 0.01;  // last-second window: 100 samples

// rows k = 0..N−1 at t = t0 + k·Ts with x_j = fx(k, j) and u = fu(k).
Metrics measure(int states, int N, const std::function<double(int, int)>& fx, const std::function<double(int)>& fu,
                double t0 = 0.0)
{
    MetricsAccumulator acc(states, kTs);
    for (int k = 0; k < N; ++k) {
        Sample s;
        s.t = t0 + k * kTs;
        for (int j = 0; j < states; ++j) s.x[j] = fx(k, j);
        s.control.u = fu(k);
        acc.add(s);
    }
    return acc.result();
}
double zero(int)
{
    return 0.0;
}
constexpr double kTol = 1e-9;  // far below the 10 ms sample period and the values worked by hand
}  // namespace

class TestMetrics : public QObject {
    Q_OBJECT
private slots:
    void settlingTime();
    void settlingWithGrowingPeak();
    void notSettled();
    void overshoot_data();
    void overshoot();
    void integralOfAbsoluteError();
    void integralOfUSquared();
    void squareWaves_data();
    void squareWaves();
    void shortTrace();
    void stateWindows();
    void resetAndErrors();
    void spanRestart();
    void spanRestartOfASettledState();
};

void TestMetrics::settlingTime()
{
    // x1 = 1 until t = 0.5, 0.5 until t = 1.2, then 0.01 (inside 2 % of the peak 1):
    // the last row outside the band is t = 1.19. x2 (a rate) settles at 1.9, but
    // settlingTimeAll looks at positions only. x3 is identically 0: settled from the first row.
    const Metrics m = measure(
        4, 201,
        [](int k, int j) {
            if (j == 0) return k < 50 ? 1.0 : k < 120 ? 0.5 : 0.01;
            if (j == 1) return k < 191 ? 1.0 : 0.0;
            if (j == 3) return k < 30 ? -2.0 : 0.0;
            return 0.0;
        },
        zero, 3.0);
    HSMC_COMPARE_NEAR(m.settlingTime[0], 1.19, kTol);
    HSMC_COMPARE_NEAR(m.settlingTime[1], 1.90, kTol);
    QCOMPARE(m.settlingTime[2], 0.0);
    HSMC_COMPARE_NEAR(m.settlingTime[3], 0.29, kTol);
    HSMC_COMPARE_NEAR(m.settlingTimeAll(), 1.19, kTol);
    HSMC_COMPARE_NEAR(m.duration, 2.0, kTol);  // measured from the first row (t = 3), not from 0
}

void TestMetrics::settlingWithGrowingPeak()
{
    // 0.1 at first, a peak of 1 at t = 0.3, then 0.015 (inside 2 % of 1, outside 2 % of 0.1
    // only before the peak): settles at t = 0.3.
    const Metrics m = measure(
        2, 100, [](int k, int j) { return j         ? 0.0
                                          : k < 30  ? 0.1
                                          : k == 30 ? 1.0
                                                    : 0.015; }, zero);
    HSMC_COMPARE_NEAR(m.settlingTime[0], 0.30, kTol);
}

void TestMetrics::notSettled()
{
    // x1 decays to 0.01 (inside 2 % of its peak 1) by t = 0.5; x3 is still at 0.5 (outside 2 % of 1)
    // at the last row; the rate x2 ends outside its band too. A state outside its band at the end
    // has not settled, whatever the trace's length: NaN, and so is the whole plant.
    auto fx = [](int k, int j) {
        if (j == 0) return k < 50 ? 1.0 : 0.01;
        if (j == 1) return k < 50 ? 0.0 : 1.0;
        if (j == 2) return k < 30 ? 1.0 : 0.5;
        return 0.0;
    };
    Metrics m = measure(4, 100, fx, zero);
    HSMC_COMPARE_NEAR(m.settlingTime[0], 0.49, kTol);
    QVERIFY(std::isnan(m.settlingTime[1]));
    QVERIFY(std::isnan(m.settlingTime[2]));
    QVERIFY(std::isnan(m.settlingTimeAll()));
    // Only positions count for the whole plant: with x3 settled, the unsettled rate x2 does not.
    m = measure(
        4, 100, [&](int k, int j) { return j == 2 ? (k < 30 ? 1.0 : 0.0) : fx(k, j); }, zero);
    HSMC_COMPARE_NEAR(m.settlingTimeAll(), 0.49, kTol);
    // A run that stopped early settled nothing, even where its trace looks quiet.
    MetricsAccumulator acc(2, kTs);
    for (int k = 0; k < 100; ++k) {
        Sample s;
        s.t = k * kTs;
        s.x[0] = k < 10 ? 1.0 : 0.0;
        acc.add(s);
    }
    HSMC_COMPARE_NEAR(acc.result().settlingTime[0], 0.09, kTol);
    acc.markStopped();
    QVERIFY(std::isnan(acc.result().settlingTime[0]));
    QVERIFY(std::isnan(acc.result().settlingTimeAll()));
    acc.reset();  // a new run: not stopped any more
    for (int k = 0; k < 100; ++k) {
        Sample s;
        s.t = k * kTs;
        s.x[0] = k < 10 ? 1.0 : 0.0;
        acc.add(s);
    }
    HSMC_COMPARE_NEAR(acc.result().settlingTime[0], 0.09, kTol);
}

void TestMetrics::overshoot_data()
{
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("opposite");
    QTest::addColumn<double>("expected");
    // The largest excursion on the side opposite to x(0).
    QTest::newRow("from +1 through -0.3") << 1.0 << -0.3 << 0.3;
    QTest::newRow("from -0.5 through +0.2") << -0.5 << 0.2 << 0.2;
    QTest::newRow("no crossing") << 1.0 << 0.4 << 0.0;
    QTest::newRow("from 0: no side") << 0.0 << 0.7 << 0.0;
}

void TestMetrics::overshoot()
{
    QFETCH(double, start);
    QFETCH(double, opposite);
    QFETCH(double, expected);
    // start, halfway, the opposite value at k = 40, a smaller swing after, then rest.
    const Metrics m = measure(
        2, 100,
        [&](int k, int j) {
            if (j) return 0.0;
            if (k == 0) return start;
            if (k < 40) return start / 2;
            if (k == 40) return opposite;
            return k < 60 ? opposite / 3 : 0.0;
        },
        zero);
    HSMC_COMPARE_NEAR(m.overshoot[0], expected, kTol);
}

void TestMetrics::integralOfAbsoluteError()
{
    // |x1| = 1 on rows 0..49 (held over [0, 0.5)), then 0: ∫|x1| dt = 0.5.
    // x2 = −2 on rows 0..24 → ∫ = 2 · 0.25 = 0.5; x3 = 0.3 throughout 101 rows → 0.3 · 1.0.
    const Metrics m = measure(
        4, 101,
        [](int k, int j) {
            if (j == 0) return k < 50 ? 1.0 : 0.0;
            if (j == 1) return k < 25 ? -2.0 : 0.0;
            if (j == 2) return 0.3;
            return 0.0;
        },
        zero);
    HSMC_COMPARE_NEAR(m.iae[0], 0.5, kTol);
    HSMC_COMPARE_NEAR(m.iae[1], 0.5, kTol);
    HSMC_COMPARE_NEAR(m.iae[2], 0.3, kTol);
    QCOMPARE(m.iae[3], 0.0);
}

void TestMetrics::integralOfUSquared()
{
    // u = 2 on rows 0..49, then 0, a single spike −7 at row 80: ∫u² = 4 · 0.5 + 49 · 0.01 = 2.49.
    const Metrics m = measure(
        2, 101, [](int, int) { return 0.0; }, [](int k) { return k < 50    ? 2.0
                                                                 : k == 80 ? -7.0
                                                                           : 0.0; });
    HSMC_COMPARE_NEAR(m.integralU2, 2.49, kTol);
    QCOMPARE(m.peakAbsU, 7.0);
}

void TestMetrics::squareWaves_data()
{
    QTest::addColumn<int>("halfPeriod");  // samples per half period; 0 = +A, 0, −A, 0, …
    QTest::addColumn<double>("rms");
    QTest::addColumn<int>("signChanges");
    QTest::addColumn<double>("variationPerSecond");
    const double A = 0.5;
    // 201 rows (2 s); the last second is rows 101..200.
    // ±A every sample: 99 sign changes in 100 samples; variation 200 · 2A over 2 s = 2A/Ts = 100.
    QTest::newRow("±A every sample") << 1 << A << 99 << 2 * A / kTs;
    // ±A every 5 samples: changes at rows 105, 110, …, 200 → 20; variation 40 jumps · 2A / 2 s = 20.
    QTest::newRow("±A every 5 samples") << 5 << A << 20 << 40 * 2 * A / 2.0;
    // +A, 0, −A, 0: zeros do not count as a sign; 50 non-zero samples alternate → 49 changes;
    // RMS = A/√2; every step is a jump of A: 200 · A / 2 s = 50.
    QTest::newRow("+A, 0, -A, 0") << 0 << A / std::sqrt(2.0) << 49 << 200 * A / 2.0;
}

void TestMetrics::squareWaves()
{
    QFETCH(int, halfPeriod);
    QFETCH(double, rms);
    QFETCH(int, signChanges);
    QFETCH(double, variationPerSecond);
    const double A = 0.5;
    auto u = [&](int k) {
        if (halfPeriod == 0) return k % 2 ? 0.0 : (k % 4 == 0 ? A : -A);
        return (k / halfPeriod) % 2 == 0 ? A : -A;
    };
    const Metrics m = measure(
        2, 201, [](int, int) { return 0.0; }, u);
    HSMC_COMPARE_NEAR(m.rmsULastSecond, rms, kTol);
    QCOMPARE(m.signChangesLastSecond, signChanges);
    HSMC_COMPARE_NEAR(m.chatteringIndex, variationPerSecond, kTol);
}

void TestMetrics::shortTrace()
{
    // 31 rows (0.3 s) of u = ±3 with large values earlier than the window would start:
    // the "last second" is all there is.
    const Metrics m = measure(
        2, 31, [](int, int) { return 0.0; }, [](int k) { return k % 2 ? -3.0 : 3.0; });
    HSMC_COMPARE_NEAR(m.rmsULastSecond, 3.0, kTol);
    QCOMPARE(m.signChangesLastSecond, 30);
    // The window keeps only the last second: 150 rows of 10 then 100 rows of 1 → RMS 1.
    const Metrics w = measure(
        2, 250, [](int, int) { return 0.0; }, [](int k) { return k < 150 ? 10.0 : 1.0; });
    HSMC_COMPARE_NEAR(w.rmsULastSecond, 1.0, kTol);
    QCOMPARE(w.signChangesLastSecond, 0);
}

void TestMetrics::stateWindows()
{
    // 201 rows (2 s); the last second is rows 101..200. State 0: ±0.2 alternating every sample
    // (99 changes, RMS 0.2); state 1: 3 until row 150, then −4 (one change; RMS over 50 rows of
    // 3 and 50 of 4 = √((9 + 16)/2)); state 2: +A, 0, −A, 0 as u's zero rule (49 changes, RMS
    // A/√2); state 3: 0 (no change, RMS 0). u stays 1: its own window is untouched.
    const double A = 0.5;
    const Metrics m = measure(
        4, 201,
        [&](int k, int j) {
            switch (j) {
                case 0:
                    return k % 2 ? -0.2 : 0.2;
                case 1:
                    return k <= 150 ? 3.0 : -4.0;
                case 2:
                    return k % 2 ? 0.0 : (k % 4 == 0 ? A : -A);
                default:
                    return 0.0;
            }
        },
        [](int) { return 1.0; });
    HSMC_COMPARE_NEAR(m.rmsXLastSecond[0], 0.2, kTol);
    QCOMPARE(m.signChangesXLastSecond[0], 99);
    HSMC_COMPARE_NEAR(m.rmsXLastSecond[1], std::sqrt((50 * 9.0 + 50 * 16.0) / 100.0), kTol);
    QCOMPARE(m.signChangesXLastSecond[1], 1);
    HSMC_COMPARE_NEAR(m.rmsXLastSecond[2], A / std::sqrt(2.0), kTol);
    QCOMPARE(m.signChangesXLastSecond[2], 49);
    QCOMPARE(m.rmsXLastSecond[3], 0.0);
    QCOMPARE(m.signChangesXLastSecond[3], 0);
    HSMC_COMPARE_NEAR(m.rmsULastSecond, 1.0, kTol);
    QCOMPARE(m.signChangesLastSecond, 0);
}

void TestMetrics::resetAndErrors()
{
    MetricsAccumulator acc(4, 1e-3);
    Sample s;
    s.x[0] = 1;
    s.control.u = 2;
    acc.add(s);
    s.t = 1e-3;
    acc.add(s);
    QCOMPARE(acc.count(), std::uint64_t(2));
    acc.reset();
    QCOMPARE(acc.count(), std::uint64_t(0));
    const Metrics m = acc.result();
    QCOMPARE(m.peakAbsU, 0.0);
    QCOMPARE(m.integralU2, 0.0);
    QCOMPARE(m.rmsULastSecond, 0.0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MetricsAccumulator(0, 1e-3));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MetricsAccumulator(kMaxStates + 1, 1e-3));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MetricsAccumulator(4, 0.0));
}

void TestMetrics::spanRestart()
{
    // Rows k = 0..399 (t = k·Ts). x1 = 1 until t = 0.5, then 0.005 (inside 2 % of the peak 1), a
    // kick to 0.5 over t = 3.00 … 3.09, 0.001 after; u = 100 at the start, 2 later, −3 at k = 350.
    // A span restarted at t = 2 (before row 200) measures only rows 200..399.
    auto x1 = [](int k) { return k < 50 ? 1.0 : (k >= 300 && k < 310 ? 0.5 : (k >= 310 ? 0.001 : 0.005)); };
    auto u = [](int k) { return k < 50 ? 100.0 : (k == 350 ? -3.0 : 2.0); };
    MetricsAccumulator acc(2, kTs);
    for (int k = 0; k < 400; ++k) {
        if (k == 200) acc.restartSpan();
        Sample s;
        s.t = k * kTs;
        s.x[0] = x1(k);
        s.control.u = u(k);
        acc.add(s);
    }
    const Metrics m = acc.result();
    QCOMPARE(acc.count(), std::uint64_t(200));
    HSMC_COMPARE_NEAR(m.duration, 1.99, kTol);
    // The kick's last row outside the band (2 % of 1) is t = 3.09: 1.09 s after the span's start.
    HSMC_COMPARE_NEAR(m.settlingTime[0], 1.09, kTol);
    QCOMPARE(m.settlingTime[1], 0.0);  // identically 0
    HSMC_COMPARE_NEAR(m.settlingTimeAll(), 1.09, kTol);
    QCOMPARE(m.peakAbsU, 3.0);  // not the start's 100
    // ∫|x1| over rows 200..398: 100 rows of 0.005, 10 of 0.5, 89 of 0.001, each Ts long.
    HSMC_COMPARE_NEAR(m.iae[0], (100 * 0.005 + 10 * 0.5 + 89 * 0.001) * kTs, kTol);
    // ∫u² over rows 200..398: 198 rows of 4 and one of 9.
    HSMC_COMPARE_NEAR(m.integralU2, (198 * 4.0 + 9.0) * kTs, kTol);
    // The same trace without a restart: the whole run, as before (settling counted from t = 0).
    const Metrics whole = measure(
        2, 400, [&](int k, int j) { return j == 0 ? x1(k) : 0.0; }, u);
    HSMC_COMPARE_NEAR(whole.settlingTime[0], 3.09, kTol);
    QCOMPARE(whole.peakAbsU, 100.0);
}

void TestMetrics::spanRestartOfASettledState()
{
    // Settled by t = 0.5 (inside 2 % of the start's peak 1); a span restarted at t = 2 that stays
    // inside the band has settled at once: 0 s, not "not settled", not 2 s, not negative.
    MetricsAccumulator acc(2, kTs);
    for (int k = 0; k < 400; ++k) {
        if (k == 200) acc.restartSpan();
        Sample s;
        s.t = k * kTs;
        s.x[0] = k < 50 ? 1.0 : (k % 2 ? 0.004 : -0.004);
        acc.add(s);
    }
    const Metrics m = acc.result();
    QCOMPARE(m.settlingTime[0], 0.0);
    QCOMPARE(m.settlingTimeAll(), 0.0);
    // A restart whose only row is outside the band at the last row: not settled.
    acc.restartSpan();
    Sample s;
    s.t = 4.0;
    s.x[0] = 0.5;
    acc.add(s);
    QVERIFY(std::isnan(acc.result().settlingTime[0]));
}

QTEST_APPLESS_MAIN(TestMetrics)
#include "tst_metrics.moc"
