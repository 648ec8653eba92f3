// SPDX-License-Identifier: MIT
// RealtimePacer against a fake clock: every case runs instantly (timing belongs in benchmarks).
#include "sim/RealtimePacer.h"

#include <QtTest>

#include <chrono>

using hsmc::core::RealtimePacer;
using namespace std::chrono_literals;
using Nanos = RealtimePacer::Nanos;

namespace {
// A clock the test moves by hand.
struct FakeClock {
    Nanos now{5s};  // any epoch: the pacer must not assume 0
    RealtimePacer::Clock fn()
    {
        return [this] { return now; };
    }
};
double seconds(Nanos n)
{
    return std::chrono::duration<double>(n).count();
}
}  // namespace

class TestRealtimePacer : public QObject {
    Q_OBJECT
private slots:
    void pacesAtRate_data()
    {
        QTest::addColumn<double>("rate");
        QTest::newRow("real time 1x") << 1.0;
        QTest::newRow("slow motion 0.1x") << 0.1;
        QTest::newRow("fast 10x") << 10.0;
    }
    void pacesAtRate()
    {
        QFETCH(double, rate);
        FakeClock clock;
        RealtimePacer pacer(clock.fn());
        pacer.setRate(rate);
        QCOMPARE(pacer.wait(0.0), Nanos::zero());  // the first sample anchors and is due at once
        // Sample at sim time 0.05 s is due 0.05 / rate wall seconds after the anchor.
        QVERIFY(qAbs(seconds(pacer.wait(0.05)) - 0.05 / rate) < 1e-8);
        clock.now += std::chrono::round<Nanos>(std::chrono::duration<double>(0.02 / rate));
        QVERIFY(qAbs(seconds(pacer.wait(0.05)) - 0.03 / rate) < 1e-8);
        clock.now += std::chrono::round<Nanos>(std::chrono::duration<double>(0.03 / rate));
        QCOMPARE(pacer.wait(0.05), Nanos::zero());
        QCOMPARE(pacer.stallResyncs(), std::uint64_t{0});
    }

    void rateIsClamped()
    {
        FakeClock clock;
        RealtimePacer pacer(clock.fn());
        pacer.setRate(0.01);
        QCOMPARE(pacer.rate(), RealtimePacer::kMinRate);
        pacer.setRate(100.0);
        QCOMPARE(pacer.rate(), RealtimePacer::kMaxRate);
        pacer.setRate(-3.0);
        QVERIFY(pacer.asFastAsPossible());
    }

    void smallLagIsCaughtUp()
    {
        FakeClock clock;
        RealtimePacer pacer(clock.fn());
        QCOMPARE(pacer.wait(0.0), Nanos::zero());
        clock.now += 50ms;  // 49 ms behind for the sample at 1 ms: within maxLag
        QCOMPARE(pacer.wait(0.001), Nanos::zero());
        QCOMPARE(pacer.stallResyncs(), std::uint64_t{0});
        // Still on the original anchor: the sample at 0.06 s is due 10 ms from now.
        QVERIFY(qAbs(seconds(pacer.wait(0.06)) - 0.010) < 1e-8);
    }

    void stallResyncsInsteadOfCatchingUp()
    {
        FakeClock clock;
        RealtimePacer pacer(clock.fn());
        QCOMPARE(pacer.wait(0.0), Nanos::zero());
        clock.now += 2s;  // a stall: sim time 0.1 s is 1.9 s late
        QCOMPARE(pacer.wait(0.1), Nanos::zero());
        QCOMPARE(pacer.stallResyncs(), std::uint64_t{1});
        // Re-anchored at (now, 0.1): the next millisecond of sim time waits a millisecond, no burst.
        QVERIFY(qAbs(seconds(pacer.wait(0.101)) - 0.001) < 1e-8);
    }

    void rateChangeReanchors()
    {
        FakeClock clock;
        RealtimePacer pacer(clock.fn());
        QCOMPARE(pacer.wait(0.0), Nanos::zero());
        clock.now += 1s;
        QCOMPARE(pacer.wait(1.0), Nanos::zero());
        pacer.setRate(0.5);
        QCOMPARE(pacer.wait(1.0), Nanos::zero());
        QVERIFY(qAbs(seconds(pacer.wait(1.1)) - 0.2) < 1e-8);
        QCOMPARE(pacer.stallResyncs(), std::uint64_t{0});
    }

    void asFastAsPossibleNeverWaits()
    {
        FakeClock clock;
        RealtimePacer pacer(clock.fn());
        pacer.setRate(0.0);
        QVERIFY(pacer.asFastAsPossible());
        for (double t : {0.0, 1.0, 100.0, 1e6}) QCOMPARE(pacer.wait(t), Nanos::zero());
        QCOMPARE(pacer.stallResyncs(), std::uint64_t{0});
    }

    void measuresRealTimeFactor()
    {
        FakeClock clock;
        RealtimePacer pacer(clock.fn());  // 0.5 s meter window
        QCOMPARE(pacer.realTimeFactor(), 0.0);
        pacer.record(0.0);
        clock.now += 250ms;
        pacer.record(0.5);
        QCOMPARE(pacer.realTimeFactor(), 0.0);  // window not complete yet
        clock.now += 250ms;
        pacer.record(1.0);
        QCOMPARE(pacer.realTimeFactor(), 2.0);  // 1 s simulated in 0.5 s of wall time
        pacer.resetMeter();
        QCOMPARE(pacer.realTimeFactor(), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestRealtimePacer)
#include "tst_realtimepacer.moc"
