// SPDX-License-Identifier: MIT
// runBatch's SIMD kernel (batch/BatchPath.h): a run's RunResult is the same bit for bit through
// the SSE2 and the AVX2 build, in any pack position and for any thread count; it agrees with the
// scalar simulator (what `hsmc-cli run` computes) sample by sample on the Pendubot's gains and
// region-of-attraction grids, with the same verdict; what the kernel cannot do exactly goes the
// scalar way; cancel stops the runs in a pack at their next poll.
#include "Near.h"
#include "PendubotGrids.h"
#include "batch/BatchPath.h"
#include "batch/PackRunner.h"
#include "sim/Scenario.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

using namespace hsmc;

namespace {

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every field of two results, bit for bit (NaN settling times included); empty when equal.
QString differences(const core::RunResult& a, const core::RunResult& b)
{
    QString d;
    if (a.status != b.status) d += QString("status %1 vs %2; ").arg(int(a.status)).arg(int(b.status));
    if (a.message != b.message) d += QString("message '%1' vs '%2'; ").arg(a.message.c_str(), b.message.c_str());
    if (!sameBits(a.tEnd, b.tEnd)) d += "tEnd; ";
    if (a.samples != b.samples) d += QString("samples %1 vs %2; ").arg(a.samples).arg(b.samples);
    if (a.lanes.size() != b.lanes.size()) return d + "lane count";
    for (std::size_t l = 0; l < a.lanes.size(); ++l) {
        const core::Metrics& x = a.lanes[l];
        const core::Metrics& y = b.lanes[l];
        auto check = [&](const char* what, double p, double q) {
            if (!sameBits(p, q))
                d += QString("lane %1 %2: %3 vs %4; ").arg(l).arg(what).arg(p, 0, 'g', 17).arg(q, 0, 'g', 17);
        };
        check("duration", x.duration, y.duration);
        for (int j = 0; j < core::kMaxStates; ++j) {
            check("settling", x.settlingTime[j], y.settlingTime[j]);
            check("overshoot", x.overshoot[j], y.overshoot[j]);
            check("iae", x.iae[j], y.iae[j]);
            check("rms x", x.rmsXLastSecond[j], y.rmsXLastSecond[j]);
            if (x.signChangesXLastSecond[j] != y.signChangesXLastSecond[j]) d += "x sign changes; ";
        }
        check("peak |u|", x.peakAbsU, y.peakAbsU);
        check("∫u²", x.integralU2, y.integralU2);
        check("chattering", x.chatteringIndex, y.chatteringIndex);
        check("rms", x.rmsULastSecond, y.rmsULastSecond);
        if (x.signChangesLastSecond != y.signChangesLastSecond) d += "sign changes; ";
    }
    return d;
}

// A short mixed list: gains cells (full length) and region-of-attraction cells (some fall), 1 s.
std::vector<core::Scenario> mixedItems()
{
    std::vector<core::Scenario> items;
    const auto gains = testing::pendubotGainsGrid(4);
    const auto roa = testing::pendubotRoaGrid(4);
    for (std::size_t i = 0; i < gains.size(); ++i) {
        items.push_back(gains[i]);
        items.push_back(roa[i]);
    }
    for (auto& s : items) s.duration = 1.0;
    // Runs that share a pack need not share their settings: other substeps, Ts and plant.
    items[1].sim.substeps = 1;
    items[2].sim.substeps = 7;
    items[3].sim.ts = 2e-3;
    items[4].plantParams["theta1"] = 0.033;
    items[6].sim.disturbance = false;
    return items;
}

core::BatchOptions threads(int n)
{
    core::BatchOptions o;
    o.threads = n;
    return o;
}

// One lane's trajectory: x and u of every published sample.
struct Trace {
    std::vector<double> values;  // per sample: x1..x4, u
};

}  // namespace

class TestBatchKernel : public QObject {
    Q_OBJECT
private slots:
    void identicalOnEveryPathWidthAndPosition()
    {
        const auto items = mixedItems();
        const auto sse2 = core::runBatchOn(items, threads(1), core::BatchPath::Sse2);
        QCOMPARE(sse2.size(), items.size());
        std::size_t fell = 0;
        for (const auto& r : sse2) fell += r.status == core::RunStatus::Fell ? 1 : 0;
        QVERIFY2(fell > 0 && fell < items.size(), "the list should hold runs that fall and runs that do not");

        // The SSE2 path on two threads, and with the list shifted by one and reversed: each item
        // then shares its vector with other runs, in other slots.
        const auto twoThreads = core::runBatchOn(items, threads(2), core::BatchPath::Sse2);
        std::vector<core::Scenario> shifted{items.back()};
        shifted.insert(shifted.end(), items.begin(), items.end());
        const auto shiftedResults = core::runBatchOn(shifted, threads(1), core::BatchPath::Sse2);
        std::vector<core::Scenario> reversed(items.rbegin(), items.rend());
        const auto reversedResults = core::runBatchOn(reversed, threads(1), core::BatchPath::Sse2);
        for (std::size_t i = 0; i < items.size(); ++i) {
            const QString where = QString("item %1").arg(i);
            QString d = differences(twoThreads[i], sse2[i]);
            QVERIFY2(d.isEmpty(), qPrintable(where + " (2 threads): " + d));
            d = differences(shiftedResults[i + 1], sse2[i]);
            QVERIFY2(d.isEmpty(), qPrintable(where + " (shifted): " + d));
            d = differences(reversedResults[items.size() - 1 - i], sse2[i]);
            QVERIFY2(d.isEmpty(), qPrintable(where + " (reversed): " + d));
        }
        // Alone in its pack.
        const auto alone = core::runBatchOn(std::span(&items[5], 1), threads(1), core::BatchPath::Sse2);
        QVERIFY2(differences(alone[0], sse2[5]).isEmpty(), qPrintable(differences(alone[0], sse2[5])));
        // The scalar path gives the same too (the kernel computes what the simulator computes).
        const auto scalar = core::runBatchOn(items, threads(1), core::BatchPath::Scalar);
        for (std::size_t i = 0; i < items.size(); ++i)
            QVERIFY2(differences(scalar[i], sse2[i]).isEmpty(),
                     qPrintable(QString("item %1 (scalar): ").arg(i) + differences(scalar[i], sse2[i])));

        if (!core::cpuHasAvx2()) QSKIP("this CPU has no AVX2: the SSE2 half passed");
        QCOMPARE(core::resolve(core::BatchPath::Avx2), core::BatchPath::Avx2);
        const auto avx2 = core::runBatchOn(items, threads(1), core::BatchPath::Avx2);
        const auto avx2Reversed = core::runBatchOn(reversed, threads(2), core::BatchPath::Avx2);
        for (std::size_t i = 0; i < items.size(); ++i) {
            QString d = differences(avx2[i], sse2[i]);
            QVERIFY2(d.isEmpty(), qPrintable(QString("item %1 (AVX2): ").arg(i) + d));
            d = differences(avx2Reversed[items.size() - 1 - i], sse2[i]);
            QVERIFY2(d.isEmpty(), qPrintable(QString("item %1 (AVX2 reversed): ").arg(i) + d));
        }
    }

    void agreesWithTheScalarSimulator_data()
    {
        QTest::addColumn<QString>("grid");
        QTest::newRow("gains-16x16") << "gains";
        QTest::newRow("roa-16x16") << "roa";
    }
    void agreesWithTheScalarSimulator()
    {
        QFETCH(QString, grid);
        const auto cells = grid == "gains" ? testing::pendubotGainsGrid(16) : testing::pendubotRoaGrid(16);
        double largest = 0.0;
        std::size_t stopped = 0;
        // In chunks, so that the traces of one chunk only are held at a time.
        constexpr std::size_t kChunk = 32;
        for (std::size_t first = 0; first < cells.size(); first += kChunk) {
            const std::span<const core::Scenario> chunk(cells.data() + first, std::min(kChunk, cells.size() - first));
            std::vector<std::vector<Trace>> traces(chunk.size(), std::vector<Trace>(2));
            const core::BatchObserver observer = [&](std::size_t item, std::uint64_t k,
                                                     std::span<const core::Sample> rows) {
                for (std::size_t l = 0; l < rows.size(); ++l) {
                    auto& v = traces[item][l].values;
                    if (v.size() != k * 5) return;  // a gap shows as a length mismatch below
                    for (int j = 0; j < 4; ++j) v.push_back(rows[l].x[j]);
                    v.push_back(rows[l].control.u);
                }
            };
            const auto kernel = core::runBatchOn(chunk, threads(2), core::BatchPath::Auto, observer);
            for (std::size_t i = 0; i < chunk.size(); ++i) {
                // The reference: the scalar simulator, as `hsmc-cli run` drives it.
                core::Simulator sim = core::makeSimulator(chunk[i]);
                std::vector<Trace> want(2);
                sim.run(chunk[i].duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
                    for (std::size_t l = 0; l < rows.size(); ++l) {
                        for (int j = 0; j < 4; ++j) want[l].values.push_back(rows[l].x[j]);
                        want[l].values.push_back(rows[l].control.u);
                    }
                });
                const QString where = QString("cell %1").arg(first + i);
                QCOMPARE(kernel[i].status, sim.status());
                QCOMPARE(kernel[i].message, sim.message());
                QCOMPARE(kernel[i].samples * 5, want[0].values.size());
                stopped += kernel[i].finished() ? 0 : 1;
                for (int l = 0; l < 2; ++l) {
                    const auto& got = traces[i][l].values;
                    QCOMPARE(got.size(), want[l].values.size());
                    for (std::size_t n = 0; n < got.size(); ++n) {
                        const double diff = std::abs(got[n] - want[l].values[n]);
                        if (!(diff <= 1e-9))
                            QFAIL(qPrintable(where + QString(" lane %1 sample %2 value %3: %4 vs %5")
                                                         .arg(l)
                                                         .arg(n / 5)
                                                         .arg(n % 5)
                                                         .arg(got[n], 0, 'g', 17)
                                                         .arg(want[l].values[n], 0, 'g', 17)));
                        largest = std::max(largest, diff);
                    }
                }
            }
        }
        qInfo("%s: largest |kernel − scalar| over every sample's x and u: %.3g; %zu of %zu runs stopped early",
              qPrintable(grid), largest, stopped, cells.size());
        // The roa grid must exercise the early stop (about half fall); the gains grid must not.
        if (grid == "roa")
            QVERIFY(stopped > cells.size() / 4 && stopped < 3 * cells.size() / 4);
        else
            QCOMPARE(stopped, std::size_t{0});
    }

    void onlyWhatTheKernelDoesExactly()
    {
        using core::detail::packable;
        const core::Scenario paper = core::Scenario::paper("pendubot");
        QVERIFY(packable(paper, core::kAllLanes));
        QVERIFY(packable(paper, 2u));   // HRFSMC alone
        QVERIFY(!packable(paper, 4u));  // no lane selected: refused by the scalar path
        QVERIFY(!packable(core::Scenario::paper("cart-double-pendulum"), core::kAllLanes));
        core::Scenario s = paper;
        s.sim.integrator = core::Integrator::Controlled;
        QVERIFY(!packable(s, core::kAllLanes));
        s = paper;
        s.truePlant.uMax = 1.0;
        QVERIFY(!packable(s, core::kAllLanes));
        s = paper;
        s.lanes[0].params.k = -1.0;  // invalid: the scalar path says why
        QVERIFY(!packable(s, core::kAllLanes));

        // What is not packable still runs, the scalar way, in input order among the kernel's items.
        core::Scenario cart = core::Scenario::paper("cart-double-pendulum");
        cart.duration = 0.2;
        core::Scenario saturated = paper;
        saturated.duration = 0.2;
        saturated.truePlant.uMax = 0.5;
        core::Scenario shortPaper = paper;
        shortPaper.duration = 0.2;
        const std::vector<core::Scenario> items{shortPaper, cart, saturated, s, shortPaper};
        const auto kernel = core::runBatchOn(items, threads(1), core::BatchPath::Sse2);
        const auto scalar = core::runBatchOn(items, threads(1), core::BatchPath::Scalar);
        for (std::size_t i = 0; i < items.size(); ++i)
            QVERIFY2(differences(kernel[i], scalar[i]).isEmpty(),
                     qPrintable(QString("item %1: ").arg(i) + differences(kernel[i], scalar[i])));
        QCOMPARE(kernel[3].status, core::RunStatus::Refused);
        QCOMPARE(kernel[1].samples, std::uint64_t{201});
    }

    void cancelStopsThePackAtItsNextPoll()
    {
        // One worker, six 5 s runs: four share the pack (eight slots, two lanes each). Cancel is
        // set while they run; they stop at their next poll (sample 1024), the two not started
        // come back cancelled before they start.
        std::vector<core::Scenario> items = core::seedSweep(core::Scenario::paper("pendubot"), 6, 1);
        std::atomic<bool> cancel{false};
        core::BatchOptions options = threads(1);
        options.cancel = &cancel;
        const core::BatchObserver observer = [&](std::size_t, std::uint64_t k, std::span<const core::Sample>) {
            if (k == 10) cancel = true;
        };
        const auto results = core::runBatchOn(items, options, core::BatchPath::Sse2, observer);
        for (std::size_t i = 0; i < 4; ++i) {
            QCOMPARE(results[i].status, core::RunStatus::Cancelled);
            QCOMPARE(results[i].samples, std::uint64_t{1024});
            HSMC_COMPARE_NEAR(results[i].tEnd, 1.023, 1e-12);
            QVERIFY(std::isnan(results[i].lanes[0].settlingTimeAll()));  // a stopped run settled nothing
        }
        for (std::size_t i = 4; i < items.size(); ++i) {
            QCOMPARE(results[i].status, core::RunStatus::Cancelled);
            QCOMPARE(results[i].samples, std::uint64_t{0});
            QCOMPARE(results[i].message, std::string("cancelled before it started"));
        }
    }
};

QTEST_APPLESS_MAIN(TestBatchKernel)
#include "tst_batchkernel.moc"
