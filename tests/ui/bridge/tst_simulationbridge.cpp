// SPDX-License-Identifier: MIT
// SimulationBridge end to end: a real worker thread, a real core Simulator. No fixed sleeps —
// every wait is QTRY_* or QSignalSpy::wait, bounded by a timeout, so the tests also hold under
// TSan (ctest -L bridge in a -DHSMC_SANITIZE=thread build).
#include "SimulationBridge.h"

#include "sim/Scenario.h"
#include "sim/Simulator.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>
#include "Near.h"

#include <cmath>
#include <memory>
#include <vector>

using hsmc::core::Sample;
using hsmc::core::Scenario;
using hsmc::ui::BridgeStatus;
using hsmc::ui::SamplePair;
using hsmc::ui::SimulationBridge;
using hsmc::ui::Target;

namespace {

constexpr int kLongWaitMs = 20000;  // generous: TSan slows everything down ~10x

std::vector<SamplePair> drainAll(SimulationBridge& b)
{
    std::vector<SamplePair> out;
    b.drain([&](const SamplePair& p) { out.push_back(p); });
    return out;
}

// The reaching gain k as recovered from one sample: u_reach = −k·S_n / Σ alpha_i b_i (SPEC §2).
double reachingGainOf(const Sample& s)
{
    return s.control.uReaching * s.control.denominator / -s.control.surfaces.Sn;
}

bool sameSample(const Sample& a, const Sample& b)
{
    const auto& ca = a.control;
    const auto& cb = b.control;
    return a.t == b.t && a.x == b.x && a.d == b.d && ca.u == cb.u && ca.uEquivalent == cb.uEquivalent &&
           ca.uReaching == cb.uReaching && ca.uSwitching == cb.uSwitching && ca.uMismatch == cb.uMismatch &&
           ca.eta == cb.eta && ca.denominator == cb.denominator && ca.lumpedBound == cb.lumpedBound &&
           ca.surfaces.s == cb.surfaces.s && ca.surfaces.layers == cb.surfaces.layers &&
           ca.surfaces.Sn == cb.surfaces.Sn && ca.singular == cb.singular;
}

}  // namespace

class TestSimulationBridge : public QObject {
    Q_OBJECT
private slots:
    void loadRejectsInvalidScenario()
    {
        SimulationBridge b;
        Scenario s = Scenario::paper("pendubot");
        s.lanes[0].params.k = -1.0;
        QString error;
        QVERIFY(!b.load(s, &error));
        QVERIFY(!error.isEmpty());
    }

    void stepOnceGivesRowZero_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart double pendulum") << "cart-double-pendulum";
    }
    void stepOnceGivesRowZero()
    {
        QFETCH(QString, plant);
        SimulationBridge b;
        QSignalSpy cleared(&b, &SimulationBridge::cleared);
        QSignalSpy applied(&b, &SimulationBridge::paramsApplied);
        const Scenario s = Scenario::paper(plant.toStdString());
        QVERIFY(b.load(s));
        QCOMPARE(cleared.count(), 1);
        b.stepOnce();
        std::vector<SamplePair> got;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size()), std::size_t{1},
                                  kLongWaitMs);
        // SPEC §6: row k holds x(t_k); row 0 is t = 0, x = x0 for both lanes.
        for (const auto& lane : got[0].lane) {
            QCOMPARE(lane.t, 0.0);
            QVERIFY(lane.x == s.x0);
        }
        QTRY_VERIFY_WITH_TIMEOUT(applied.count() >= 2, kLongWaitMs);  // load reports both lanes
        QCOMPARE(b.appliedParams(0).n, s.lanes[0].params.n);
        QTRY_VERIFY_WITH_TIMEOUT(b.status().produced == 1, kLongWaitMs);
        QVERIFY(!b.status().running);
        // Exactly one: a second step gives the next row, nothing came in between.
        b.stepOnce();
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size()), std::size_t{2},
                                  kLongWaitMs);
        QCOMPARE(got[1].lane[0].t, s.sim.ts);
    }

    void runProducesPauseStops()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        b.setRate(10.0);
        b.run();
        std::vector<SamplePair> got;
        QTRY_VERIFY_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size() > 20),
                                 kLongWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(b.status().running, kLongWaitMs);
        b.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
        b.drain([&](const SamplePair& p) { got.push_back(p); });
        // The status after the pause counts every sample produced; all of them reached us.
        QCOMPARE(static_cast<std::size_t>(b.status().produced), got.size());
        // Consecutive rows, Ts apart, nothing dropped at 10x with a 16k ring drained here.
        for (std::size_t k = 1; k < got.size(); ++k)
            HSMC_COMPARE_NEAR(got[k].lane[0].t - got[k - 1].lane[0].t, 1e-3, 1e-12);
        // Paused: a step adds exactly the next row, proving nothing ran in between.
        const double last = got.back().lane[0].t;
        b.stepOnce();
        std::vector<SamplePair> more;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { more.push_back(p); }), more.size()),
                                  std::size_t{1}, kLongWaitMs);
        HSMC_COMPARE_NEAR(more[0].lane[0].t, (last + 1e-3), 1e-12);
    }

    void setParameterReachesSimulator()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        QSignalSpy applied(&b, &SimulationBridge::paramsApplied);
        QSignalSpy edits(&b, &SimulationBridge::editApplied);
        QString error;
        QVERIFY(!b.setParameter(Target::Both, "k", -2.0, &error));  // refused, nothing sent
        QVERIFY(!error.isEmpty());
        QVERIFY(!b.setParameter(Target::Both, "no_such_parameter", 1.0, &error));
        const double k = 7.25;
        QVERIFY(b.setParameter(Target::Both, "k", k, &error));
        QCOMPARE(b.scenario().lanes[0].params.k, k);
        QTRY_VERIFY_WITH_TIMEOUT(b.appliedParams(0).k == k && b.appliedParams(1).k == k, kLongWaitMs);
        QVERIFY(applied.count() >= 2);
        QTRY_VERIFY_WITH_TIMEOUT(edits.count() >= 1, kLongWaitMs);
        QCOMPARE(edits.last().at(0).toDouble(), 0.0);  // took effect before row 0

        b.stepOnce();
        std::vector<SamplePair> got;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size()), std::size_t{1},
                                  kLongWaitMs);
        for (const auto& lane : got[0].lane) {
            QVERIFY(lane.control.surfaces.Sn != 0.0);
            HSMC_COMPARE_NEAR(reachingGainOf(lane), k, 1e-9 * k);
        }

        // One lane only: the other keeps its value.
        QVERIFY(b.setParameter(Target::Hrfsmc, "k", 2.5));
        QTRY_COMPARE_WITH_TIMEOUT(b.appliedParams(1).k, 2.5, kLongWaitMs);
        QCOMPARE(b.appliedParams(0).k, k);
    }

    void latestEditWins()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        b.setRate(0.0);
        b.run();
        double last = 0.0;
        for (int i = 0; i < 1000; ++i) {
            last = 1.0 + 0.001 * i;
            QVERIFY(b.setParameter(Target::Both, "k", last));
            if (i % 100 == 0) b.drain([](const SamplePair&) {});  // keep the worker busy meanwhile
        }
        QTRY_VERIFY_WITH_TIMEOUT(
            (b.drain([](const SamplePair&) {}), b.appliedParams(0).k == last && b.appliedParams(1).k == last),
            kLongWaitMs);
        b.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
        b.drain([](const SamplePair&) {});
        b.stepOnce();
        std::vector<SamplePair> got;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size()), std::size_t{1},
                                  kLongWaitMs);
        HSMC_COMPARE_NEAR(reachingGainOf(got[0].lane[0]), last, 1e-9);
    }

    void fixedDurationStops()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        QSignalSpy stopped(&b, &SimulationBridge::stopped);
        b.setDuration(0.05);
        QCOMPARE(b.scenario().duration, 0.05);
        b.setRate(0.0);
        b.run();
        std::vector<SamplePair> got;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), stopped.count()), 1,
                                  kLongWaitMs);
        b.drain([&](const SamplePair& p) { got.push_back(p); });
        QVERIFY(!stopped.first().at(0).toString().isEmpty());
        // Rows t = 0, Ts, …, 0.05: like core::Simulator::run(0.05).
        QCOMPARE(got.size(), std::size_t{51});
        HSMC_COMPARE_NEAR(got.back().lane[0].t, 0.05, 1e-12);
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running && b.status().produced == 51, kLongWaitMs);
    }

    void divergenceStopsWithMessage()
    {
        SimulationBridge b;
        Scenario s = Scenario::paper("pendubot");
        s.x0[1] = 5e3;  // beyond the divergence limit of 1e3
        QVERIFY(b.load(s));
        QSignalSpy stopped(&b, &SimulationBridge::stopped);
        b.run();
        QVERIFY(stopped.wait(kLongWaitMs));
        QVERIFY2(stopped.first().at(0).toString().contains("diverged"), qPrintable(stopped.first().at(0).toString()));
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
        QCOMPARE(drainAll(b).size(), std::size_t{0});
    }

    void fallStopsWithMessage()
    {
        // Next to the Pendubot's singular weight (lambda1 ≈ 1.896) the links fall over: the lab
        // hears of it as of a divergence, through stopped(), with what left and the bound.
        SimulationBridge b;
        Scenario s = Scenario::paper("pendubot");
        for (auto& lane : s.lanes) QVERIFY(!hsmc::core::setParameter(lane.params, "lambda1", 1.92));
        QVERIFY(b.load(s));
        QSignalSpy stopped(&b, &SimulationBridge::stopped);
        b.setRate(0.0);
        b.run();
        QTRY_VERIFY_WITH_TIMEOUT((drainAll(b), stopped.count() == 1), kLongWaitMs);
        const QString message = stopped.first().at(0).toString();
        QVERIFY2(message.contains("fell") && message.contains("link 1") && message.contains("angle_limit"),
                 qPrintable(message));
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
    }

    void editsArriveAsEvents()
    {
        // An edit of both lanes is one event of the event log, stamped with the sample it took
        // effect before, and the same edit in words for the plot mark.
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        QSignalSpy events(&b, &SimulationBridge::eventApplied);
        QSignalSpy edits(&b, &SimulationBridge::editApplied);
        b.stepOnce();
        b.stepOnce();
        QTRY_VERIFY_WITH_TIMEOUT((drainAll(b), b.status().produced == 2), kLongWaitMs);
        QVERIFY(b.setParameter(Target::Both, "eta", 2.5));
        QTRY_COMPARE_WITH_TIMEOUT(events.count(), 1, kLongWaitMs);
        const auto e = events.first().at(1).value<hsmc::core::Event>();
        QCOMPARE(hsmc::core::toText(e), std::string("@2 edit lanes=3 eta=2.5"));
        QCOMPARE(events.first().at(0).toDouble(), 2e-3);
        QTRY_COMPARE_WITH_TIMEOUT(edits.count(), 1, kLongWaitMs);
        QCOMPARE(edits.first().at(1).toString(), QString("HRSMC, HRFSMC: eta = 2.5"));
        // The same value again changes nothing: no event, no mark.
        QVERIFY(b.setParameter(Target::Both, "eta", 2.5));
        b.stepOnce();
        QTRY_VERIFY_WITH_TIMEOUT((drainAll(b), b.status().produced == 3), kLongWaitMs);
        QCOMPARE(events.count(), 1);
        QCOMPARE(b.appliedParams(0).eta, 2.5);
        QCOMPARE(b.appliedParams(1).eta, 2.5);
    }

    void singularLawStopsWithMessage()
    {
        // |Σ alpha_i b_i| ≈ 32 at the Pendubot's x0 (SPEC §5.1 b(0)); a threshold above it makes the
        // law report itself singular on the first sample.
        SimulationBridge b;
        Scenario s = Scenario::paper("pendubot");
        s.lanes[1].params.singularThreshold = 1e6;
        QVERIFY(b.load(s));
        QSignalSpy stopped(&b, &SimulationBridge::stopped);
        b.setRate(0.0);
        b.run();
        QVERIFY(stopped.wait(kLongWaitMs));
        const QString message = stopped.first().at(0).toString();
        QVERIFY2(message.contains("HRFSMC") && message.contains("singular"), qPrintable(message));
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
        // Running again re-reports the stop instead of silently doing nothing.
        b.run();
        QTRY_COMPARE_WITH_TIMEOUT(stopped.count(), 2, kLongWaitMs);
    }

    void resetReturnsToZero()
    {
        SimulationBridge b;
        const Scenario s = Scenario::paper("pendubot");
        QVERIFY(b.load(s));
        QSignalSpy cleared(&b, &SimulationBridge::cleared);
        b.setRate(10.0);
        b.run();
        std::size_t before = 0;
        // QTRY_* re-evaluates its expression after success: keep side effects idempotent.
        QTRY_VERIFY_WITH_TIMEOUT((before += drainAll(b).size(), before > 0 && b.status().simTime > 0.01), kLongWaitMs);
        b.reset();
        QCOMPARE(cleared.count(), 1);
        QCOMPARE(b.status().simTime, 0.0);
        // The first sample delivered after reset() is row 0 again (still running).
        std::vector<SamplePair> got;
        QTRY_VERIFY_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), !got.empty()), kLongWaitMs);
        QCOMPARE(got.front().lane[0].t, 0.0);
        QVERIFY(got.front().lane[0].x == s.x0);
        b.pause();
    }

    void destructionDuringFastRunIsPrompt()
    {
        auto b = std::make_unique<SimulationBridge>(nullptr, 256);
        QVERIFY(b->load(Scenario::paper("cart-double-pendulum")));
        b->setRate(0.0);
        b->run();
        // Let it fill the ring and block on backpressure, then also drain a bit so it is mid-run.
        QTRY_VERIFY_WITH_TIMEOUT((drainAll(*b), b->status().produced > 300), kLongWaitMs);
        QElapsedTimer timer;
        timer.start();
        b.reset();
        QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    }

    void fullRingDropsAtRealTime()
    {
        SimulationBridge b(nullptr, 4);
        QVERIFY(b.load(Scenario::paper("pendubot")));
        b.setRate(10.0);
        b.run();
        // Never drained: the ring fills and every further sample is dropped and counted.
        QTRY_VERIFY_WITH_TIMEOUT(b.status().dropped > 10, kLongWaitMs);
        b.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
        const BridgeStatus st = b.status();
        QCOMPARE(drainAll(b).size(), std::size_t{4});
        QCOMPARE(st.produced, st.dropped + 4);
    }

    void fastRunLosesNothing()
    {
        // As fast as possible with a tiny ring: backpressure instead of drops.
        SimulationBridge b(nullptr, 8);
        QVERIFY(b.load(Scenario::paper("pendubot")));
        QSignalSpy stopped(&b, &SimulationBridge::stopped);
        b.setDuration(0.2);
        b.setRate(0.0);
        b.run();
        std::size_t n = 0;
        QTRY_VERIFY_WITH_TIMEOUT((n += b.drain([](const SamplePair&) {}), stopped.count() == 1), kLongWaitMs);
        n += b.drain([](const SamplePair&) {});
        QCOMPARE(n, std::size_t{201});
        QTRY_COMPARE_WITH_TIMEOUT(b.status().dropped, std::uint64_t{0}, kLongWaitMs);
    }

    void reportsRateAndRealTimeFactor()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        QSignalSpy status(&b, &SimulationBridge::statusChanged);
        b.setRate(50.0);  // clamped to 10x
        QTRY_COMPARE_WITH_TIMEOUT(b.status().rate, 10.0, kLongWaitMs);
        b.setRate(3.0);
        b.run();
        // The meter needs one full ~0.5 s window of wall time; only its sign is asserted here
        // (its accuracy is RealtimePacer's test, with a fake clock).
        QTRY_VERIFY_WITH_TIMEOUT((b.drain([](const SamplePair&) {}), b.status().realTimeFactor > 0.0), kLongWaitMs);
        QCOMPARE(b.status().rate, 3.0);
        QVERIFY(b.status().running);
        QVERIFY(status.count() >= 2);  // run, then the periodic reports
        b.pause();
        QTRY_VERIFY_WITH_TIMEOUT(!b.status().running, kLongWaitMs);
        QCOMPARE(b.status().realTimeFactor, 0.0);  // paused: nothing is being simulated
    }

    void matchesDirectSimulator_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<quint64>("seed");
        QTest::newRow("pendubot seed 1") << "pendubot" << quint64{1};
        QTest::newRow("pendubot seed 42") << "pendubot" << quint64{42};
        QTest::newRow("cart double pendulum seed 7") << "cart-double-pendulum" << quint64{7};
    }
    void matchesDirectSimulator()
    {
        QFETCH(QString, plant);
        QFETCH(quint64, seed);
        Scenario s = Scenario::paper(plant.toStdString(), 5.0);
        s.sim.seed = seed;
        const double duration = 0.3;

        std::vector<SamplePair> direct;
        auto sim = hsmc::core::makeSimulator(s);
        sim.run(duration, [&](std::uint64_t, std::span<const Sample> rows) {
            direct.push_back(SamplePair{{rows[0], rows[1]}});
        });

        SimulationBridge b;
        QVERIFY(b.load(s));
        QSignalSpy stopped(&b, &SimulationBridge::stopped);
        b.setDuration(duration);
        b.setRate(0.0);
        b.run();
        std::vector<SamplePair> got;
        QTRY_VERIFY_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), stopped.count() == 1),
                                 kLongWaitMs);
        b.drain([&](const SamplePair& p) { got.push_back(p); });

        QCOMPARE(got.size(), direct.size());
        for (std::size_t k = 0; k < got.size(); ++k)
            for (int lane = 0; lane < 2; ++lane)
                QVERIFY2(sameSample(got[k].lane[lane], direct[k].lane[lane]),
                         qPrintable(QString("row %1 lane %2").arg(k).arg(lane)));
    }

    void editTsKeepsTimeContinuous()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        QSignalSpy edits(&b, &SimulationBridge::editApplied);
        b.stepOnce();
        b.stepOnce();
        auto cfg = b.scenario().sim;
        cfg.ts = 2e-3;
        QVERIFY(b.setSimulation(cfg));
        b.stepOnce();
        b.stepOnce();
        std::vector<SamplePair> got;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size()), std::size_t{4},
                                  kLongWaitMs);
        QCOMPARE(got[2].lane[0].t, 2e-3);
        HSMC_COMPARE_NEAR(got[3].lane[0].t, 4e-3, 1e-15);
        QTRY_VERIFY_WITH_TIMEOUT(edits.count() == 1, kLongWaitMs);
        cfg.ts = -1.0;
        QString error;
        QVERIFY(!b.setSimulation(cfg, &error));
        QVERIFY(!error.isEmpty());
    }

    void loadSwitchesPlantAndDropsOldSamples()
    {
        SimulationBridge b;
        QVERIFY(b.load(Scenario::paper("pendubot")));
        b.setRate(10.0);
        b.run();
        QTRY_VERIFY_WITH_TIMEOUT(b.status().produced > 5, kLongWaitMs);  // old samples wait in the ring
        const Scenario cart = Scenario::paper("cart-double-pendulum");
        QSignalSpy applied(&b, &SimulationBridge::paramsApplied);
        QVERIFY(b.load(cart));
        QTRY_VERIFY_WITH_TIMEOUT(applied.count() >= 2 && b.appliedParams(0).n == 3, kLongWaitMs);
        QVERIFY(!b.status().running);
        b.stepOnce();
        std::vector<SamplePair> got;
        QTRY_COMPARE_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { got.push_back(p); }), got.size()), std::size_t{1},
                                  kLongWaitMs);
        QCOMPARE(got[0].lane[0].t, 0.0);
        QVERIFY(got[0].lane[1].x == cart.x0);
    }
};

QTEST_GUILESS_MAIN(TestSimulationBridge)
#include "tst_simulationbridge.moc"
