// SPDX-License-Identifier: MIT
// MonteCarlo: runs spread over threads give exactly what one run per seed gives on its own.
#include "MonteCarlo.h"

#include <QTest>

using namespace hsmc;

namespace {
// One side-by-side run of s with this seed, on this thread: the reference.
io::MonteCarloRun sequential(core::Scenario s, std::uint64_t seed)
{
    s.sim.seed = seed;
    core::Simulator sim = core::makeSimulator(s);
    core::MetricsAccumulator a(sim.plant().states(), s.sim.ts), b(sim.plant().states(), s.sim.ts);
    sim.run(s.duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
        a.add(rows[0]);
        b.add(rows[1]);
    });
    io::MonteCarloRun r;
    r.seed = seed;
    r.lane[0] = a.result();
    r.lane[1] = b.result();
    r.stopped = sim.status() != core::RunStatus::Running;
    return r;
}
}  // namespace

class TestMonteCarlo : public QObject {
    Q_OBJECT
private slots:
    void matchesSequentialRuns_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart double pendulum") << "cart-double-pendulum";
    }
    void matchesSequentialRuns()
    {
        QFETCH(QString, plant);
        core::Scenario s = core::Scenario::paper(plant.toStdString(), 0.01);
        s.duration = 0.5;
        const auto summary = io::runMonteCarlo(s, 12, 100);
        QCOMPARE(summary.runs.size(), std::size_t{12});
        QCOMPARE(summary.stoppedRuns, 0);
        for (std::size_t i = 0; i < summary.runs.size(); ++i) {
            const auto& got = summary.runs[i];
            QCOMPARE(got.seed, 100 + i);  // in seed order, whatever thread ran it
            const auto want = sequential(s, got.seed);
            for (int lane = 0; lane < 2; ++lane) {
                // Bit-identical: the runs share nothing but the const scenario.
                QCOMPARE(got.lane[lane].peakAbsU, want.lane[lane].peakAbsU);
                QCOMPARE(got.lane[lane].integralU2, want.lane[lane].integralU2);
                QCOMPARE(got.lane[lane].rmsULastSecond, want.lane[lane].rmsULastSecond);
                QCOMPARE(got.lane[lane].iae[0], want.lane[lane].iae[0]);
            }
        }
        // Different seeds, different disturbance: the runs are not copies of one another.
        QVERIFY(summary.runs[0].lane[0].integralU2 != summary.runs[1].lane[0].integralU2);
    }
    void countsStoppedRuns()
    {
        core::Scenario s = core::Scenario::paper("pendubot", 0.01);
        s.duration = 0.5;
        s.x0 = {2000.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // outside the ±1000 divergence box from the start
        const auto summary = io::runMonteCarlo(s, 5, 1);
        QCOMPARE(summary.stoppedRuns, 5);
    }
    void zeroRunsIsEmpty()
    {
        QCOMPARE(io::runMonteCarlo(core::Scenario::paper("pendubot"), 0).runs.size(), std::size_t{0});
    }
};

QTEST_GUILESS_MAIN(TestMonteCarlo)
#include "tst_montecarlo.moc"
