// SPDX-License-Identifier: MIT
// TraceBuffer: the recent window keeps exactly the last N seconds, the whole-run view stays
// bounded however long the run, and its min/max buckets keep the envelope of a square wave.
#include "TraceBuffer.h"

#include "plants/Plant.h"
#include "sim/Signals.h"

#include <QtTest>

#include <cmath>
#include <vector>

using hsmc::core::Sample;
using hsmc::ui::TraceBuffer;

namespace {
// The buffer stores the Pendubot's signal catalogue; the tests read x1 and u from it.
std::vector<hsmc::core::SignalInfo> catalog()
{
    return hsmc::core::signalCatalog(*hsmc::core::makePlant("pendubot"));
}
const int kX1 = hsmc::core::findSignal(catalog(), "x1");
const int kU = hsmc::core::findSignal(catalog(), "u");

Sample sampleAt(double t, double u)
{
    Sample s;
    s.t = t;
    s.x[0] = std::sin(t);
    s.control.u = u;
    return s;
}
}  // namespace

class TestTraceBuffer : public QObject {
    Q_OBJECT
private slots:
    void recentWindowKeepsTheLastSeconds_data()
    {
        QTest::addColumn<double>("window");
        QTest::addColumn<double>("ts");
        QTest::addColumn<double>("runSeconds");
        QTest::newRow("10 s at 1 kHz, run 25 s") << 10.0 << 1e-3 << 25.0;
        QTest::newRow("2 s at 10 ms, run 3 s") << 2.0 << 1e-2 << 3.0;
        QTest::newRow("shorter run than window") << 10.0 << 1e-3 << 4.0;
    }
    void recentWindowKeepsTheLastSeconds()
    {
        QFETCH(double, window);
        QFETCH(double, ts);
        QFETCH(double, runSeconds);
        TraceBuffer b(catalog(), window, ts);
        const auto n = static_cast<int>(std::lround(runSeconds / ts));
        for (int k = 0; k <= n; ++k) b.add(sampleAt(k * ts, 0.0));
        QVERIFY(b.recentSize() > 0);
        // Oldest first, newest last, time increasing.
        const QPointF last = b.recentPoint(kX1, b.recentSize() - 1);
        QCOMPARE(last.x(), n * ts);
        QCOMPARE(last.y(), static_cast<double>(static_cast<float>(std::sin(n * ts))));
        const QPointF first = b.recentPoint(kX1, 0);
        if (runSeconds > window)
            QVERIFY(first.x() <= runSeconds - window + 1e-9);
        else
            QCOMPARE(first.x(), 0.0);
        QVERIFY(first.x() >= runSeconds - window - 10 * ts);  // at most a few samples of slack
        for (std::size_t i = 1; i < b.recentSize(); ++i)
            QVERIFY(b.recentPoint(kX1, i).x() > b.recentPoint(kX1, i - 1).x());
    }

    void aLongFineWindowIsBoundedAndKeepsItsLengthAndPeaks()
    {
        // 600 s at 0.1 ms is 6·10⁶ samples: more than the ring holds. Two signals keep it quick.
        std::vector<hsmc::core::SignalInfo> two{catalog()[static_cast<std::size_t>(kX1)],
                                                catalog()[static_cast<std::size_t>(kU)]};
        const double window = 600.0, ts = 1e-4;
        TraceBuffer b(two, window, ts);
        QVERIFY(b.recentStride() > 1);
        // Samples per pair of rows such that the window fits: ⌈2·6·10⁶ / 262 144⌉ = 46 or so.
        QVERIFY(2.0 * window / ts / static_cast<double>(b.recentStride()) <= TraceBuffer::kMaxRecentRows);
        const int n = static_cast<int>(std::lround(700.0 / ts));          // 700 s: the ring wraps
        const int spike = static_cast<int>(std::lround(650.0 / ts)) + 7;  // inside a group, not at its edge
        for (int k = 0; k <= n; ++k) {
            Sample s;
            s.t = k * ts;
            s.x[0] = k == spike ? 5.0 : (k == spike + 1 ? -4.0 : 0.25);
            b.add(s);
        }
        QVERIFY(b.recentSize() <= TraceBuffer::kMaxRecentRows);
        // Still the whole window (not the last 26 s that 262 144 raw rows would hold).
        QVERIFY(b.recentPoint(0, 0).x() <= 700.0 - window + 1e-6);
        // The one-sample peaks survive the reduction, exactly.
        double lo = 0.0, hi = 0.0;
        QVERIFY(b.range(0, 640.0, 660.0, false, lo, hi));
        QCOMPARE(hi, 5.0);
        QCOMPARE(lo, -4.0);
        QVERIFY(b.range(0, 100.0, 600.0, false, lo, hi));
        QCOMPARE(lo, 0.25);
        QCOMPARE(hi, 0.25);
    }

    void decimateKeepsEachColumnsExtremes_data()
    {
        QTest::addColumn<int>("columns");
        QTest::newRow("1000 columns for 10 000 samples") << 1000;
        QTest::newRow("37 columns (uneven)") << 37;
        QTest::newRow("more columns than samples") << 20000;
    }
    void decimateKeepsEachColumnsExtremes()
    {
        QFETCH(int, columns);
        // u = ±1 alternating every sample (chattering): every column of the window holds a +1 and a
        // −1, so the reduced curve must touch both in each column.
        const double ts = 1e-3;
        TraceBuffer b(catalog(), 10.0, ts);
        for (int k = 0; k <= 12000; ++k) b.add(sampleAt(k * ts, k % 2 ? 1.0 : -1.0));
        const double t0 = 2.0, t1 = 12.0;
        std::vector<QPointF> pts;
        b.decimate(kU, t0, t1, columns, pts);
        QVERIFY(!pts.empty());
        QVERIFY(pts.size() <= 2 * static_cast<std::size_t>(columns) + 3);
        for (std::size_t i = 1; i < pts.size(); ++i) QVERIFY(pts[i].x() > pts[i - 1].x());  // time order
        // The extremes over [t0, t1] are exactly those of the raw samples (what range() finds).
        double lo = 0.0, hi = 0.0, rlo = 1e9, rhi = -1e9;
        QVERIFY(b.range(kU, t0, t1, false, lo, hi));
        for (const QPointF& p : pts) {
            if (p.x() < t0 || p.x() > t1) continue;
            rlo = std::min(rlo, p.y());
            rhi = std::max(rhi, p.y());
        }
        QCOMPARE(rlo, lo);
        QCOMPARE(rhi, hi);
        // Every column holds a +1 and a −1 sample, so each reduced point is one of them.
        if (columns <= 1000)
            for (const QPointF& p : pts) QCOMPARE(std::abs(p.y()), 1.0);
        // The line starts at the sample before t0 and ends at the last one.
        QVERIFY(pts.front().x() < t0);
        QCOMPARE(pts.back().x(), 12.0);
    }

    void wholeRunIsBoundedAndKeepsTheEnvelope()
    {
        // One hour at 1 kHz of a ±1 square wave switching every sample (chattering).
        const std::size_t maxBuckets = 1024;
        TraceBuffer b(catalog(), 10.0, 1e-3, maxBuckets);
        const int n = 3600 * 1000;
        for (int k = 0; k < n; ++k) b.add(sampleAt(k * 1e-3, (k % 2) ? 1.0 : -1.0));
        QVERIFY(b.wholeSize() <= 2 * maxBuckets);
        QVERIFY(b.wholeSize() >= maxBuckets / 2);  // merging halves at most
        double lo = 0.0, hi = 0.0;
        QVERIFY(b.range(kU, 0.0, 3600.0, true, lo, hi));
        QCOMPARE(lo, -1.0);
        QCOMPARE(hi, 1.0);
        // Every bucket spans the square wave: min -1 and max +1.
        for (std::size_t i = 0; i < b.wholeSize(); ++i) QCOMPARE(std::abs(b.wholePoint(kU, i).y()), 1.0);
        // Times increase and cover the run.
        QVERIFY(b.wholePoint(kU, b.wholeSize() - 1).x() > 3590.0);
        for (std::size_t i = 2; i < b.wholeSize(); i += 2)
            QVERIFY(b.wholePoint(kU, i).x() > b.wholePoint(kU, i - 2).x());
    }

    void rangeOfTheRecentWindow()
    {
        TraceBuffer b(catalog(), 10.0, 1e-3);
        for (int k = 0; k <= 1000; ++k) b.add(sampleAt(k * 1e-3, k * 1e-3));  // u = t
        double lo = 0.0, hi = 0.0;
        QVERIFY(b.range(kU, 0.25, 0.5, false, lo, hi));
        QCOMPARE(lo, static_cast<double>(0.25f));
        QCOMPARE(hi, static_cast<double>(0.5f));
        QVERIFY(!b.range(kU, 2.0, 3.0, false, lo, hi));
    }

    void everySignalOfTheCatalogueIsKept_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart") << "cart-double-pendulum";
    }
    void everySignalOfTheCatalogueIsKept()
    {
        // A sample whose every field holds its own value: each signal must come back as the one
        // core::signalValue reads (to float precision), in the ring and in the buckets — u's parts,
        // eta and the d_i as well as what the default rows show.
        QFETCH(QString, plant);
        const auto list = hsmc::core::signalCatalog(*hsmc::core::makePlant(plant.toStdString()));
        Sample s;
        double next = 1.0;
        s.t = 0.5;
        for (double& x : s.x) x = next++;
        s.control.u = next++;
        s.control.uEquivalent = next++;
        s.control.uReaching = next++;
        s.control.uSwitching = next++;
        s.control.uMismatch = next++;
        for (double& v : s.control.surfaces.s) v = next++;
        for (double& v : s.control.surfaces.layers) v = next++;
        s.control.surfaces.Sn = next++;
        s.control.eta = next++;
        for (double& v : s.d) v = -(next++);
        TraceBuffer b(list, 10.0, 1e-3);
        b.add(s);
        QCOMPARE(b.signalCount(), static_cast<int>(list.size()));
        for (int c = 0; c < b.signalCount(); ++c) {
            const auto want = static_cast<double>(static_cast<float>(hsmc::core::signalValue(s, list[c])));
            QCOMPARE(b.recentPoint(c, 0).y(), want);
            QCOMPARE(b.wholePoint(c, 0).y(), want);  // the bucket's min
            QCOMPARE(b.wholePoint(c, 1).y(), want);  // and max
        }
        QCOMPARE(b.recentPoint(b.signalIndex("eta"), 0).y(), s.control.eta);
        QCOMPARE(b.recentPoint(b.signalIndex("d1"), 0).y(), s.d[0]);
    }

    void clearAndResize()
    {
        TraceBuffer b(catalog(), 10.0, 1e-3);
        for (int k = 0; k < 5000; ++k) b.add(sampleAt(k * 1e-3, 0.0));
        b.configure(2.0, 1e-3);  // keeps the newest 2 s
        QVERIFY(b.recentSize() <= 2008);
        QCOMPARE(b.recentPoint(kU, b.recentSize() - 1).x(), 4999e-3);
        b.clear();
        QVERIFY(b.empty());
        QCOMPARE(b.recentSize(), std::size_t{0});
        QCOMPARE(b.wholeSize(), std::size_t{0});
    }
};

QTEST_APPLESS_MAIN(TestTraceBuffer)
#include "tst_tracebuffer.moc"
