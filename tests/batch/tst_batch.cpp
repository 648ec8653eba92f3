// SPDX-License-Identifier: MIT
// core::runBatch: results in input order and bit-identical to one run per scenario on its own,
// whatever the thread count; the seed is each scenario's own; progress, cancel, stopped and
// invalid items.
#include "Near.h"
#include "batch/Batch.h"
#include "batch/BatchPath.h"
#include "metrics/MetricsAccumulator.h"
#include "sim/Scenario.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

using namespace hsmc;

namespace {

// The reference: s run by hand on this thread (a Simulator and one accumulator per lane).
std::vector<core::Metrics> byHand(const core::Scenario& s)
{
    core::Simulator sim = core::makeSimulator(s);
    std::vector<core::MetricsAccumulator> acc(s.lanes.size(), core::MetricsAccumulator(sim.plant().states(), s.sim.ts));
    sim.run(s.duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
        for (std::size_t i = 0; i < rows.size(); ++i) acc[i].add(rows[i]);
    });
    std::vector<core::Metrics> out;
    for (auto& a : acc) {
        if (sim.status() != core::RunStatus::Running) a.markStopped();
        out.push_back(a.result());
    }
    return out;
}

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every measure of two lanes' metrics, bit for bit (NaN settling times included).
QString differences(const core::Metrics& a, const core::Metrics& b)
{
    QString d;
    auto check = [&](const char* what, double x, double y) {
        if (!sameBits(x, y)) d += QString("%1: %2 vs %3; ").arg(what).arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
    };
    for (int j = 0; j < a.states; ++j) {
        check("settling", a.settlingTime[j], b.settlingTime[j]);
        check("overshoot", a.overshoot[j], b.overshoot[j]);
        check("iae", a.iae[j], b.iae[j]);
    }
    check("peak |u|", a.peakAbsU, b.peakAbsU);
    check("∫u²", a.integralU2, b.integralU2);
    check("chattering", a.chatteringIndex, b.chatteringIndex);
    check("rms", a.rmsULastSecond, b.rmsULastSecond);
    if (a.signChangesLastSecond != b.signChangesLastSecond) d += "sign changes; ";
    return d;
}

}  // namespace

class TestBatch : public QObject {
    Q_OBJECT
private slots:
    void matchesRunsByHandForAnyThreadCount_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<int>("threads");
        for (const QString& plant : {QStringLiteral("pendubot"), QStringLiteral("cart-double-pendulum")})
            for (int threads : {1, 2, 5})
                QTest::newRow(qPrintable(QString("%1, %2 thread(s)").arg(plant).arg(threads))) << plant << threads;
    }
    void matchesRunsByHandForAnyThreadCount()
    {
        QFETCH(QString, plant);
        QFETCH(int, threads);
        core::Scenario s = core::Scenario::paper(plant.toStdString(), 0.01);
        s.duration = 0.5;
        const auto items = core::seedSweep(s, 12, 100);
        for (std::size_t i = 0; i < items.size(); ++i) QCOMPARE(items[i].sim.seed, 100 + i);
        core::BatchOptions options;
        options.threads = threads;
        const auto results = core::runBatch(items, options);
        QCOMPARE(results.size(), items.size());
        for (std::size_t i = 0; i < results.size(); ++i) {
            QVERIFY2(results[i].finished(), results[i].message.c_str());
            QCOMPARE(results[i].lanes.size(), std::size_t{2});
            QCOMPARE(results[i].samples, std::uint64_t{501});  // t = 0, 1 ms, …, 0.5 s
            const auto want = byHand(items[i]);
            for (int lane = 0; lane < 2; ++lane) {
                const QString d = differences(results[i].lanes[lane], want[lane]);
                QVERIFY2(d.isEmpty(), qPrintable(QString("item %1 lane %2: %3").arg(i).arg(lane).arg(d)));
            }
        }
        // Each item's own seed: different disturbance, different runs.
        QVERIFY(results[0].lanes[0].integralU2 != results[1].lanes[0].integralU2);
    }

    void resultsInInputOrder()
    {
        // Items of very different lengths finish out of order on two threads; each result must
        // still sit at its item's index: its end time is its own duration.
        std::vector<core::Scenario> items;
        const double durations[] = {0.8, 0.01, 0.4, 0.02, 0.6, 0.03, 0.2, 0.05};
        for (double d : durations) {
            core::Scenario s = core::Scenario::paper("pendubot");
            s.duration = d;
            items.push_back(s);
        }
        core::BatchOptions options;
        options.threads = 2;
        const auto results = core::runBatch(items, options);
        QCOMPARE(results.size(), items.size());
        for (std::size_t i = 0; i < items.size(); ++i) {
            QVERIFY(results[i].finished());
            HSMC_COMPARE_NEAR(results[i].tEnd, durations[i], 1e-12);
        }
    }

    void sameSeedSameResult()
    {
        core::Scenario s = core::Scenario::paper("pendubot");
        s.duration = 0.3;
        s.sim.seed = 9;
        const std::vector<core::Scenario> items{s, s, s};
        const auto results = core::runBatch(items);
        for (std::size_t i = 1; i < items.size(); ++i)
            for (int lane = 0; lane < 2; ++lane)
                QVERIFY(differences(results[i].lanes[lane], results[0].lanes[lane]).isEmpty());
    }

    void progressCountsEveryItem()
    {
        std::vector<core::Scenario> shortItems = core::seedSweep(core::Scenario::paper("pendubot"), 9, 1);
        for (auto& s : shortItems) s.duration = 0.05;
        std::vector<std::size_t> seen, totals;
        std::mutex m;
        core::BatchOptions options;
        options.threads = 3;
        options.progress = [&](std::size_t done, std::size_t total) {
            // Called from the workers: record only (QtTest's macros belong to the test's thread).
            std::lock_guard lock(m);  // the batch serialises calls; this lock only documents it
            seen.push_back(done);
            totals.push_back(total);
        };
        (void)core::runBatch(shortItems, options);
        QCOMPARE(seen.size(), std::size_t{9});
        for (std::size_t i = 0; i < seen.size(); ++i) {
            QCOMPARE(seen[i], i + 1);
            QCOMPARE(totals[i], std::size_t{9});
        }
    }

    void cancelStopsTheRest()
    {
        std::vector<core::Scenario> items = core::seedSweep(core::Scenario::paper("pendubot"), 6, 1);
        for (auto& s : items) s.duration = 0.05;
        std::atomic<bool> cancel{false};
        core::BatchOptions options;
        options.threads = 1;  // one worker: the order of the items is the order they run in
        options.cancel = &cancel;
        options.progress = [&](std::size_t done, std::size_t) {
            if (done == 2) cancel = true;
        };
        // The scalar path runs one item at a time; the kernel's pack runs several at once (its
        // cancel: tst_batchkernel).
        const auto results = core::runBatchOn(items, options, core::BatchPath::Scalar);
        QVERIFY(results[0].finished() && results[1].finished());
        for (std::size_t i = 2; i < results.size(); ++i) {
            QCOMPARE(results[i].status, core::RunStatus::Cancelled);
            QVERIFY(!results[i].message.empty());
        }
        // Cancelled before the start: nothing runs at all.
        const auto none = core::runBatch(items, options);
        for (const auto& r : none) QCOMPARE(r.status, core::RunStatus::Cancelled);
    }

    void stoppedAndInvalidItems()
    {
        core::Scenario ok = core::Scenario::paper("pendubot");
        ok.duration = 0.1;
        core::Scenario diverges = ok;
        diverges.x0 = {2000.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // outside the ±1000 divergence box from the start
        core::Scenario invalid = ok;
        invalid.lanes[1].params.k = -1.0;
        const std::vector<core::Scenario> items{ok, diverges, invalid, ok};
        const auto results = core::runBatch(items);
        QVERIFY(results[0].finished());
        QCOMPARE(results[1].status, core::RunStatus::Diverged);
        QCOMPARE(results[1].samples, std::uint64_t{0});
        QCOMPARE(results[2].status, core::RunStatus::Refused);
        QVERIFY2(QString::fromStdString(results[2].message).contains("k must be"), results[2].message.c_str());
        QVERIFY(results[3].finished());
        // A stopped run has settled nothing.
        QVERIFY(std::isnan(results[1].lanes[0].settlingTimeAll()));
    }

    void selectedLanesOnly()
    {
        core::Scenario s = core::Scenario::paper("pendubot");
        s.duration = 0.2;
        const std::vector<core::Scenario> items{s};
        core::BatchOptions options;
        options.lanes = 2;  // lane 1 (HRFSMC) alone
        const auto one = core::runBatch(items, options);
        const auto both = core::runBatch(items);
        QCOMPARE(one[0].lanes.size(), std::size_t{1});
        // The lanes share nothing but the disturbance sequence, so HRFSMC alone is HRFSMC beside HRSMC.
        QVERIFY(differences(one[0].lanes[0], both[0].lanes[1]).isEmpty());
    }

    void zeroItemsIsEmpty() { QCOMPARE(core::runBatch({}).size(), std::size_t{0}); }
};

QTEST_APPLESS_MAIN(TestBatch)
#include "tst_batch.moc"
