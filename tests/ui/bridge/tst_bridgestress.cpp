// SPDX-License-Identifier: MIT
// SimulationBridge under load: 10 000 parameter edits fired at a run going as fast as possible,
// interleaved with pause, run, reset, stepOnce, rate, Ts/fuzzy/mismatch edits and plant switches (a load
// of the other plant's paper scenario), with the ring drained on a timer as the lab window does.
//
// Asserts: the test finishes (no deadlock: every wait is bounded); every delivered sample is
// finite, both lanes carry the same t, and t increases within a run (no sample of a replaced run
// arrives after cleared()); and when the dust
// settles the parameters the simulator holds (appliedParams after the last paramsApplied) are the
// last ones sent, and the next sample is computed with them. Built with -DHSMC_SANITIZE=thread,
// `ctest -L threads` runs it under TSan.
#include "SimulationBridge.h"

#include "control/ControllerParams.h"
#include "sim/Scenario.h"

#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using hsmc::core::ControllerParams;
using hsmc::core::MismatchTerm;
using hsmc::core::Scenario;
using hsmc::ui::SamplePair;
using hsmc::ui::SimulationBridge;
using hsmc::ui::Target;

namespace {

constexpr int kEdits = 10000;
constexpr int kLongWaitMs = 60000;  // generous: TSan slows everything down ~10x
constexpr std::uint64_t kSeed = 20240611;

// Every field of two parameter sets, by name (ControllerParams has no operator==); empty when equal.
std::string difference(const ControllerParams& a, const ControllerParams& b)
{
    if (a.n != b.n) return "n " + std::to_string(a.n) + " vs " + std::to_string(b.n);
    if (a.mismatch != b.mismatch) return "mismatch";
    if (a.singularThreshold != b.singularThreshold) return "singularThreshold";
    for (const auto& name : hsmc::core::parameterNames(a.n)) {
        const double va = *hsmc::core::getParameter(a, name), vb = *hsmc::core::getParameter(b, name);
        if (va != vb) return name + " " + std::to_string(va) + " vs " + std::to_string(vb);
    }
    return {};
}

}  // namespace

class TestBridgeStress : public QObject {
    Q_OBJECT
private slots:
    void editsStormAFastRun();
};

void TestBridgeStress::editsStormAFastRun()
{
    SimulationBridge b;
    std::mt19937_64 gen(kSeed);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); };
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(gen); };

    // What the GUI thread sees: checked in the drain, reported at the end (no QVERIFY in a lambda).
    double lastT = -std::numeric_limits<double>::infinity();
    std::size_t delivered = 0, clears = 0;
    QString firstProblem;
    connect(&b, &SimulationBridge::cleared, this, [&] {
        lastT = -std::numeric_limits<double>::infinity();
        ++clears;
    });
    auto sink = [&](const SamplePair& p) {
        ++delivered;
        const double t = p.lane[0].t;
        if (!firstProblem.isEmpty()) return;
        if (p.lane[1].t != t)
            firstProblem = QStringLiteral("lanes disagree on t at %1").arg(t);
        else if (!(t > lastT))
            firstProblem = QStringLiteral("t went from %1 to %2 within one run").arg(lastT).arg(t);
        for (const auto& lane : p.lane)
            for (double v : lane.x)
                if (!std::isfinite(v)) firstProblem = QStringLiteral("non-finite x at t = %1").arg(t);
        lastT = t;
    };
    QTimer frame;  // the lab window's frame timer
    frame.setInterval(16);
    connect(&frame, &QTimer::timeout, this, [&] { b.drain(sink); });
    frame.start();

    const char* plants[] = {"pendubot", "cart-double-pendulum"};
    int plant = 0;
    QVERIFY(b.load(Scenario::paper(plants[plant])));
    b.setDuration(std::nullopt);
    b.setRate(0.0);
    b.run();
    bool running = true;

    const Target targets[] = {Target::Both, Target::Hrsmc, Target::Hrfsmc};
    int sent = 0, refused = 0, switches = 0;
    for (int i = 0; i < kEdits; ++i) {
        const Scenario& sc = b.scenario();
        const ControllerParams& base = sc.lanes[0].params;
        const int n = base.n;
        // Values near the paper's, always valid: the edits are accepted, the run mostly keeps going.
        const Scenario paper = Scenario::paper(sc.plant);
        std::string name;
        double value = 0.0;
        switch (pick(6)) {
            case 0: {
                const int j = pick(n);
                name = "c" + std::to_string(j + 1);
                value = paper.lanes[0].params.c[j] * uniform(0.7, 1.3);
                break;
            }
            case 1: {
                const int j = pick(n - 1);
                name = "lambda" + std::to_string(j + 1);
                value = paper.lanes[0].params.lambda[j] * uniform(0.8, 1.02);
                break;
            }
            case 2:
                name = "k", value = paper.lanes[0].params.k * uniform(0.5, 2.0);
                break;
            case 3:
                name = "eta", value = uniform(0.0, 3.0);
                break;
            case 4:
                name = "k1", value = uniform(0.001, 0.1);
                break;
            default:
                name = "s_scale", value = uniform(0.1, 10.0);
                break;
        }
        QString error;
        if (b.setParameter(targets[pick(3)], name, value, &error))
            ++sent;
        else {
            ++refused;
            QVERIFY2(false, qPrintable(QString::fromStdString(name) + " refused: " + error));
        }

        // The interleaved commands, at co-prime periods so they meet in every order.
        if (i % 97 == 13) {
            b.pause();
            running = false;
        }
        if (i % 131 == 7) {
            b.run();
            running = true;
        }
        if (i % 211 == 5) b.stepOnce();
        if (i % 503 == 101) b.reset();
        if (i % 389 == 17) {
            hsmc::core::FuzzyParams f = b.scenario().lanes[1].params.fuzzy;
            f.k1 = uniform(0.001, 0.1);
            QVERIFY(b.setFuzzy(Target::Hrfsmc, f));
        }
        if (i % 317 == 3) b.setMismatch(targets[pick(3)], static_cast<MismatchTerm>(pick(3)));
        if (i % 701 == 300) {
            auto cfg = b.scenario().sim;
            cfg.ts = pick(2) ? 1e-3 : 5e-4;
            QVERIFY(b.setSimulation(cfg));
        }
        // A spell at 10x real time now and then: the pacer's wait is cut short by the edits.
        if (i % 577 == 200) b.setRate(10.0);
        if (i % 577 == 260) b.setRate(0.0);
        if (i % 1000 == 999) {
            // A plant switch as the lab does it: load the other plant's paper case, keep running.
            plant = 1 - plant;
            QVERIFY(b.load(Scenario::paper(plants[plant])));
            ++switches;
            if (running) b.run();
        }
        // Spread the storm over ~1-2 s of wall time (the run advances between bursts) and let the
        // GUI-thread timers (drain, reports) run, as the lab's event loop would.
        if (i % 10 == 0) QTest::qWait(1);
    }
    QCOMPARE(sent, kEdits);
    QCOMPARE(refused, 0);
    QCOMPARE(switches, kEdits / 1000);

    // Settle: one last edit per lane, then a step, so the worker has applied everything sent.
    b.pause();
    QVERIFY(b.setParameter(Target::Hrsmc, "k", 2.5));
    QVERIFY(b.setParameter(Target::Hrfsmc, "k", 3.25));
    const ControllerParams expected[2] = {b.scenario().lanes[0].params, b.scenario().lanes[1].params};
    b.reset();  // a fresh run, so the next step is not refused by an earlier stop
    const std::size_t before = delivered;
    QSignalSpy applied(&b, &SimulationBridge::paramsApplied);
    b.stepOnce();
    QTRY_VERIFY_WITH_TIMEOUT(delivered > before, kLongWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(
        difference(b.appliedParams(0), expected[0]).empty() && difference(b.appliedParams(1), expected[1]).empty(),
        kLongWaitMs);
    QVERIFY(!applied.isEmpty());
    // The last paramsApplied of each lane carries the last value sent.
    for (int lane = 0; lane < 2; ++lane) {
        for (qsizetype j = applied.count() - 1; j >= 0; --j) {
            if (applied.at(j).at(0).toInt() != lane) continue;
            const auto p = applied.at(j).at(1).value<ControllerParams>();
            QVERIFY2(difference(p, expected[lane]).empty(), difference(p, expected[lane]).c_str());
            break;
        }
    }
    // A second step round trip: nothing stale arrives afterwards to overwrite them.
    std::vector<SamplePair> last;
    frame.stop();
    b.stepOnce();
    QTRY_VERIFY_WITH_TIMEOUT((b.drain([&](const SamplePair& p) { last.push_back(p); }), !last.empty()), kLongWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(!b.status().running && b.status().produced >= 2, kLongWaitMs);
    for (int lane = 0; lane < 2; ++lane)
        QVERIFY2(difference(b.appliedParams(lane), expected[lane]).empty(),
                 difference(b.appliedParams(lane), expected[lane]).c_str());
    // And the sample is computed with them: u_reach = −k·S_n / Σ alpha_i b_i (SPEC §2).
    for (int lane = 0; lane < 2; ++lane) {
        const auto& c = last.back().lane[lane].control;
        QVERIFY(c.surfaces.Sn != 0.0);
        const double k = c.uReaching * c.denominator / -c.surfaces.Sn;
        QVERIFY2(std::abs(k - expected[lane].k) < 1e-9 * expected[lane].k, std::to_string(k).c_str());
    }

    QVERIFY2(firstProblem.isEmpty(), qPrintable(firstProblem));
    QVERIFY(clears >= static_cast<std::size_t>(switches));
    QVERIFY2(delivered > 1000, std::to_string(delivered).c_str());  // the run really ran under the storm
    qInfo("%d edits, %d plant switches, %zu samples delivered, %zu clears", sent, switches, delivered, clears);
}

QTEST_GUILESS_MAIN(TestBridgeStress)
#include "tst_bridgestress.moc"
