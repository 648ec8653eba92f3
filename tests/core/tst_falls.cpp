// SPDX-License-Identifier: MIT
// A plant that falls: a link whose absolute angle from upright leaves ±angle_limit (default π/2),
// or a cart that leaves its ±track_limit (default 1 m), stops the run with RunStatus::Fell and a
// message naming the time, what left and the bound. The absolute angles are written out here
// from the plants' conventions (Help ▸ Method, "The plants"), not read from the plants' tables:
//   Pendubot x = [q1 − π/2, q1', q2, q2']: link 1 at x1, link 2 at x1 + x3 (x3 = q2 is relative);
//   cart double pendulum x = [th2 − th1, ·, th1, ·, xc, ·]: lower rod th1 = x3, upper th2 = x1 + x3;
//   cart-pole x = [th, ·, xc, ·]: the pole at x1, the cart at x3;
//   rotary pendulum x = [al, ·, th, ·]: the pendulum at x1 (the arm turns freely, no bound).
#include "CoreTestTypes.h"
#include "sim/PaperCases.h"
#include "sim/Scenario.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace hsmc::core;

namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

struct Physical {
    double angle[2];  // absolute angles from upright, rad
    double cart;      // m (0 for the Pendubot)
};

Physical physical(const std::string& plant, const State& x)
{
    if (plant == "pendubot") return {{x[0], x[0] + x[2]}, 0.0};
    if (plant == "cart-pole") return {{x[0], x[0]}, x[2]};
    if (plant == "furuta-pendulum") return {{x[0], x[0]}, 0.0};
    return {{x[2], x[0] + x[2]}, x[4]};
}

// The largest |absolute angle| and |cart position| along the rows published.
struct Peak {
    double angle = 0.0, cart = 0.0;
};

struct Outcome {
    RunStatus status;
    std::string message;
    std::vector<Sample> rows;  // lane 0
    State stopState{};         // lane 0's state when it stopped
    Peak peak;
};

Outcome run(const Scenario& s, std::size_t lane = 0)
{
    Simulator sim = makeSingle(s, lane);
    Outcome o;
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        o.rows.push_back(rows[0]);
        const Physical p = physical(s.plant, rows[0].x);
        o.peak.angle = std::max({o.peak.angle, std::abs(p.angle[0]), std::abs(p.angle[1])});
        o.peak.cart = std::max(o.peak.cart, std::abs(p.cart));
    });
    o.status = sim.status();
    o.message = sim.message();
    o.stopState = sim.state(0);
    return o;
}

}  // namespace

class TestFalls : public QObject {
    Q_OBJECT
private slots:
    void fallsUnderABadGain_data();
    void fallsUnderABadGain();
    void theCartLeavesItsTrack();
    void theBoundIsTheSetting_data();
    void theBoundIsTheSetting();
    void fallenFromTheStart();
    void everyPaperCaseStaysInside_data();
    void everyPaperCaseStaysInside();
    void limitsAreValidated();
};

void TestFalls::fallsUnderABadGain_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    QTest::addColumn<QString>("gain");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("what");  // the link that leaves first
    // Next to the Pendubot's singular weight lambda1 ≈ 1.896: before, this run ended at
    // x1 = −41.6 rad with "settling time 3.000 s".
    QTest::newRow("pendubot lambda1 = 1.92 hrsmc") << "pendubot"
                                                   << "hrsmc"
                                                   << "lambda1" << 1.92 << "link 1";
    QTest::newRow("pendubot lambda1 = 1.92 hrfsmc") << "pendubot"
                                                    << "hrfsmc"
                                                    << "lambda1" << 1.92 << "link 1";
    QTest::newRow("pendubot c1 = 1") << "pendubot"
                                     << "hrsmc"
                                     << "c1" << 1.0 << "link 1";
    // Layer weights of the wrong sign: the hierarchy pushes the rods over.
    QTest::newRow("cart lambda2 = -0.317") << "cart-double-pendulum"
                                           << "hrsmc"
                                           << "lambda2" << -0.317 << "lower rod";
    QTest::newRow("cart lambda1 = -0.819") << "cart-double-pendulum"
                                           << "hrfsmc"
                                           << "lambda1" << -0.819 << "upper rod";
}

void TestFalls::fallsUnderABadGain()
{
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    QFETCH(QString, gain);
    QFETCH(double, value);
    QFETCH(QString, what);
    Scenario s = Scenario::paper(plant.toStdString());
    const std::size_t lane = *findLane(s, controller.toStdString());
    QVERIFY(!setParameter(s.lanes[lane].params, gain.toStdString(), value));
    const Outcome o = run(s, lane);
    QVERIFY2(o.status == RunStatus::Fell, o.message.c_str());
    QVERIFY(!o.rows.empty());
    // Every published row stood inside the envelope; the state it stopped at did not.
    QVERIFY2(o.peak.angle <= kHalfPi && o.peak.cart <= 1.0, qPrintable(QString::number(o.peak.angle)));
    const Physical p = physical(s.plant, o.stopState);
    const int which = what == "upper rod" || what == "link 2" ? 1 : 0;
    QVERIFY2(std::abs(p.angle[which]) > kHalfPi, qPrintable(QString::number(p.angle[which])));
    // The message names the controller, the time, what left, its angle and the bound.
    const QString m = QString::fromStdString(o.message);
    const double tStop = o.rows.back().t + s.sim.ts;
    QVERIFY2(m.contains(controller.toUpper()) && m.contains("fell") && m.contains(what) && m.contains("upright") &&
                 m.contains("1.5708") && m.contains("angle_limit"),
             qPrintable(m));
    QVERIFY2(m.contains(QString("t = %1 s").arg(tStop, 0, 'g', 9)), qPrintable(m));
    QVERIFY2(m.contains(QString::number(p.angle[which], 'g', 6)), qPrintable(m));
    // Stopped stays stopped.
    Simulator sim = makeSingle(s, lane);
    sim.run(s.duration, [](std::uint64_t, std::span<const Sample>) {});
    std::vector<Sample> rows(1);
    QVERIFY(!sim.step(rows));
}

void TestFalls::theCartLeavesItsTrack()
{
    // The paper's gains from x0 with the cart at 0.95 m: the cart swings out past 1 m.
    Scenario s = Scenario::paper("cart-double-pendulum");
    s.x0[4] = 0.95;
    const Outcome o = run(s);
    QVERIFY2(o.status == RunStatus::Fell, o.message.c_str());
    QVERIFY(std::abs(o.stopState[4]) > 1.0);
    QVERIFY(o.peak.cart <= 1.0);
    const QString m = QString::fromStdString(o.message);
    QVERIFY2(m.contains("cart") && m.contains("±1 m") && m.contains("track_limit"), qPrintable(m));
}

void TestFalls::theBoundIsTheSetting_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<bool>("angle");
    QTest::newRow("pendubot angle") << "pendubot" << true;
    QTest::newRow("cart angle") << "cart-double-pendulum" << true;
    QTest::newRow("cart track") << "cart-double-pendulum" << false;
}

void TestFalls::theBoundIsTheSetting()
{
    // With the bound set just under the paper run's own peak, the run stops at the first sample
    // past it, and every row before is the unbounded run's; just above the peak, nothing falls.
    QFETCH(QString, plant);
    QFETCH(bool, angle);
    Scenario s = Scenario::paper(plant.toStdString());
    const Outcome free = run(s);
    QVERIFY(free.status == RunStatus::Running);
    const double peak = angle ? free.peak.angle : free.peak.cart;
    QVERIFY(peak > 0.0);

    Scenario tight = s;
    (angle ? tight.sim.angleLimit : tight.sim.trackLimit) = 0.95 * peak;
    const Outcome o = run(tight);
    QVERIFY2(o.status == RunStatus::Fell, o.message.c_str());
    std::size_t first = 0;  // the first row of the free run past the tight bound
    for (; first < free.rows.size(); ++first) {
        const Physical p = physical(s.plant, free.rows[first].x);
        const double q = angle ? std::max(std::abs(p.angle[0]), std::abs(p.angle[1])) : std::abs(p.cart);
        if (q > 0.95 * peak) break;
    }
    QCOMPARE(o.rows.size(), first);
    for (std::size_t k = 0; k < first; ++k) QVERIFY(o.rows[k].x == free.rows[k].x);

    Scenario loose = s;
    (angle ? loose.sim.angleLimit : loose.sim.trackLimit) = 1.05 * peak;
    QVERIFY(run(loose).status == RunStatus::Running);
}

void TestFalls::fallenFromTheStart()
{
    // Link 1 upright-ish, link 2 folded 2 rad back relative to it: link 2 is past 90° at t = 0.
    Scenario s = Scenario::paper("pendubot");
    s.x0 = State{0.1, 0.0, -2.0, 0.0, 0.0, 0.0};
    const Outcome o = run(s);
    QVERIFY(o.status == RunStatus::Fell);
    QVERIFY(o.rows.empty());
    QVERIFY2(
        QString::fromStdString(o.message).contains("link 2") && QString::fromStdString(o.message).contains("t = 0 s"),
        o.message.c_str());
}

void TestFalls::everyPaperCaseStaysInside_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<double>("k1");
    for (const PaperCase& c : paperCases())
        for (double k1 : {0.01, 5.0})
            QTest::addRow("%s k1 = %g", std::string(c.plant).c_str(), k1) << QString::fromUtf8(c.plant.data()) << k1;
}

void TestFalls::everyPaperCaseStaysInside()
{
    QFETCH(QString, plant);
    QFETCH(double, k1);
    const Scenario s = Scenario::paper(plant.toStdString(), k1);
    for (std::size_t lane = 0; lane < s.lanes.size(); ++lane) {
        const Outcome o = run(s, lane);
        QVERIFY2(o.status == RunStatus::Running, o.message.c_str());
        // Far inside: the paper's runs start 0.1 rad from upright and never swing past 0.5 rad.
        QVERIFY2(o.peak.angle < 0.5, qPrintable(QString::number(o.peak.angle)));
        QVERIFY2(o.peak.cart < 0.5, qPrintable(QString::number(o.peak.cart)));
    }
}

void TestFalls::limitsAreValidated()
{
    for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        SimulationConfig c;
        c.angleLimit = bad;
        QVERIFY(validate(c).value_or("").find("angle_limit") != std::string::npos);
        c = SimulationConfig{};
        c.trackLimit = bad;
        QVERIFY(validate(c).value_or("").find("track_limit") != std::string::npos);
    }
    // The defaults: π/2 from upright, ±1 m of track.
    QCOMPARE(SimulationConfig{}.angleLimit, kHalfPi);
    QCOMPARE(SimulationConfig{}.trackLimit, 1.0);
}

QTEST_APPLESS_MAIN(TestFalls)
#include "tst_falls.moc"
