// SPDX-License-Identifier: MIT
// The simulator (SPEC §6) and the closed loops it produces (SPEC §5, §7).
// Transients are compared pointwise; after the surface is reached a sliding-mode trace is
// chaotic, so the rest is compared through stable quantities: bands, RMS, the chattering
// amplitude predicted from the gains by SPEC §3.
#include "CoreTestTypes.h"
#include "Near.h"
#include "io/Csv.h"
#include "metrics/MetricsAccumulator.h"
#include "sim/Scenario.h"

#include <boost/numeric/odeint.hpp>

#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

using namespace hsmc::core;
Q_DECLARE_METATYPE(hsmc::core::MismatchTerm)

namespace {
// All rows of all lanes: trace[lane][k].
using Trace = std::vector<std::vector<Sample>>;

Trace record(Simulator& sim, double duration)
{
    Trace trace(sim.lanes());
    sim.run(duration, [&](std::uint64_t, std::span<const Sample> rows) {
        for (std::size_t l = 0; l < rows.size(); ++l) trace[l].push_back(rows[l]);
    });
    return trace;
}

bool sameBits(const Sample& a, const Sample& b)
{
    auto eq = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    bool ok = eq(a.t, b.t) && eq(a.control.u, b.control.u) && eq(a.control.eta, b.control.eta) &&
              eq(a.control.uEquivalent, b.control.uEquivalent) && eq(a.control.uSwitching, b.control.uSwitching) &&
              eq(a.control.uMismatch, b.control.uMismatch) && eq(a.control.uReaching, b.control.uReaching) &&
              eq(a.control.surfaces.Sn, b.control.surfaces.Sn);
    for (int j = 0; j < kMaxStates; ++j) ok = ok && eq(a.x[j], b.x[j]);
    for (int i = 0; i < kMaxSubsystems; ++i)
        ok = ok && eq(a.d[i], b.d[i]) && eq(a.control.surfaces.s[i], b.control.surfaces.s[i]);
    return ok;
}

std::string csvText(const Trace& trace, int n)
{
    std::ostringstream out;
    CsvWriter writer(out, n, {"controller"});
    writer.writeHeader();
    const std::string names[] = {"hrsmc", "hrfsmc"};
    for (std::size_t k = 0; k < trace[0].size(); ++k)
        for (std::size_t l = 0; l < trace.size(); ++l) writer.writeRow(trace[l][k], std::span(&names[l], 1));
    return out.str();
}

double rmsLastSecond(const std::vector<Sample>& rows, double ts)
{
    const auto window = static_cast<std::size_t>(std::llround(1.0 / ts));
    double sum = 0;
    for (std::size_t k = rows.size() - window; k < rows.size(); ++k) sum += rows[k].control.u * rows[k].control.u;
    return std::sqrt(sum / static_cast<double>(window));
}

// SPEC §2–3 from the gains alone: alpha_i, D = Σ |alpha_i| dbar_i, Σ alpha_i b_i(0).
struct Prediction {
    double D, den0;
};
Prediction predict(const Plant& plant, const ControllerParams& p)
{
    const Dynamics fb0 = plant.dynamics(State{});
    Prediction pr{0, 0};
    for (int i = 0; i < p.n; ++i) {
        double alpha = 1;
        for (int j = i; j < p.n - 1; ++j) alpha *= p.lambda[j];
        pr.D += std::abs(alpha) * p.dbar[i];
        pr.den0 += alpha * fb0.b[i];
    }
    return pr;
}

double maxAbs(const std::vector<Sample>& rows, int j, double fromTime)
{
    double m = 0;
    for (const Sample& r : rows)
        if (r.t >= fromTime) m = std::max(m, std::abs(r.x[j]));
    return m;
}
}  // namespace

class TestSimulator : public QObject {
    Q_OBJECT
private slots:
    void tolerancesADoubleCannotResolveAreRefused_data();
    void tolerancesADoubleCannotResolveAreRefused();
    void tightestToleranceStillFinishes();
    void settlesFromPaperX0_data();
    void settlesFromPaperX0();
    void speedOrdering_data();
    void speedOrdering();
    void chatteringAmplitude_data();
    void chatteringAmplitude();
    void sameSeedSameTrace();
    void differentSeedDiffers();
    void zeroOrderHold_data();
    void zeroOrderHold();
    void sampleTimes();
    void disturbance_data();
    void disturbance();
    void disturbanceSequence();
    void divergenceStops_data();
    void divergenceStops();
    void singularStops();
    void controlledStepperAgrees();
    void changingTsKeepsTimeContinuous();
    void editsApplyAtNextStep();
    void invalidEditsRefused();
};

void TestSimulator::settlesFromPaperX0_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("convergedBy");  // s
    // SPEC §7: the Pendubot's links converge in about 0.6 s and 1.5 s; the double pendulum in
    // about 3.5 s. From |x0| = 0.1 "converged" here means within 0.01 (a tenth of x0) from then on.
    QTest::newRow("pendubot k1=0.01") << "pendubot" << 0.01 << 1.5;
    QTest::newRow("pendubot k1=5") << "pendubot" << 5.0 << 1.5;
    QTest::newRow("cart k1=0.01") << "cart-double-pendulum" << 0.01 << 3.5;
    QTest::newRow("cart k1=5") << "cart-double-pendulum" << 5.0 << 3.5;
}

void TestSimulator::settlesFromPaperX0()
{
    QFETCH(QString, plant);
    QFETCH(double, k1);
    QFETCH(double, convergedBy);
    const Scenario s = Scenario::paper(plant.toStdString(), k1);
    Simulator sim = makeSimulator(s);
    const Trace trace = record(sim, s.duration);
    QVERIFY2(sim.status() == RunStatus::Running, sim.message().c_str());
    const int n = sim.plant().subsystems();
    for (std::size_t lane = 0; lane < 2; ++lane) {
        const char* who = lane == 0 ? "HRSMC" : "HRFSMC";
        for (int i = 0; i < n; ++i) {
            // Positions (angles, cart) converge by the paper's time and stay in a small band at the end.
            const double after = maxAbs(trace[lane], 2 * i, convergedBy);
            const double end = maxAbs(trace[lane], 2 * i, s.duration - 1.0);
            QVERIFY2(after < 0.01,
                     qPrintable(
                         QString("%1 x%2 reaches %3 after %4 s").arg(who).arg(2 * i + 1).arg(after).arg(convergedBy)));
            QVERIFY2(end < 5e-3,
                     qPrintable(QString("%1 x%2 reaches %3 in the last second").arg(who).arg(2 * i + 1).arg(end)));
        }
    }
}

void TestSimulator::speedOrdering_data()
{
    QTest::addColumn<QString>("plant");
    QTest::newRow("pendubot") << "pendubot";
    QTest::newRow("cart") << "cart-double-pendulum";
}

void TestSimulator::speedOrdering()
{
    // SPEC §7: HRSMC responds faster than HRFSMC with k1 = 0.01; HRFSMC with k1 = 5 is faster
    // than with k1 = 0.01. Measured by the time the whole plant settles (2 % of each peak).
    QFETCH(QString, plant);
    auto settling = [&](double k1) {
        const Scenario s = Scenario::paper(plant.toStdString(), k1);
        Simulator sim = makeSimulator(s);
        std::vector<MetricsAccumulator> acc(2, MetricsAccumulator(sim.plant().states(), s.sim.ts));
        sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
            for (std::size_t l = 0; l < 2; ++l) acc[l].add(rows[l]);
        });
        return std::pair{acc[0].result().settlingTimeAll(), acc[1].result().settlingTimeAll()};
    };
    const auto [hrsmc, slow] = settling(0.01);
    const auto [hrsmc5, fast] = settling(5.0);
    QCOMPARE(hrsmc, hrsmc5);  // k1 is HRFSMC's only
    QVERIFY2(hrsmc < slow, qPrintable(QString("HRSMC %1 s, HRFSMC(0.01) %2 s").arg(hrsmc).arg(slow)));
    QVERIFY2(fast < slow, qPrintable(QString("HRFSMC(5) %1 s, HRFSMC(0.01) %2 s").arg(fast).arg(slow)));
}

void TestSimulator::chatteringAmplitude_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<hsmc::core::MismatchTerm>("mismatch");
    for (const char* plant : {"pendubot", "cart-double-pendulum"}) {
        QTest::addRow("%s sgn", plant) << QString(plant) << MismatchTerm::Sgn;
        QTest::addRow("%s none", plant) << QString(plant) << MismatchTerm::None;
    }
}

void TestSimulator::chatteringAmplitude()
{
    // SPEC §3: on the surface u is the equivalent control plus a square wave of amplitude
    //   HRSMC:  (eta + D) / |Σ alpha_i b_i(0)|,   HRFSMC: D / |Σ alpha_i b_i(0)|  (mismatch sgn),
    // since eta(S_n) → 0 as S_n → 0. Dropping the mismatch term leaves HRSMC with eta/|Σ alpha b|
    // and removes the square wave from HRFSMC altogether.
    QFETCH(QString, plant);
    QFETCH(hsmc::core::MismatchTerm, mismatch);
    Scenario s = Scenario::paper(plant.toStdString());
    s.lanes[0].params.mismatch = s.lanes[1].params.mismatch = mismatch;
    Simulator sim = makeSimulator(s);
    const Trace trace = record(sim, s.duration);
    QVERIFY(sim.status() == RunStatus::Running);
    const Prediction pr = predict(sim.plant(), s.lanes[0].params);
    const double hrsmcRms = rmsLastSecond(trace[0], s.sim.ts);
    const double hrfsmcRms = rmsLastSecond(trace[1], s.sim.ts);
    const double fuzzyPrediction = pr.D / std::abs(pr.den0);
    if (mismatch == MismatchTerm::Sgn) {
        const double expected = (s.lanes[0].params.eta + pr.D) / std::abs(pr.den0);
        HSMC_COMPARE_NEAR(hrsmcRms / expected, 1, 0.1,
                          QString("HRSMC RMS %1, predicted %2").arg(hrsmcRms).arg(expected));
        HSMC_COMPARE_NEAR(hrfsmcRms / fuzzyPrediction, 1, 0.1,
                          QString("HRFSMC RMS %1, predicted %2").arg(hrfsmcRms).arg(fuzzyPrediction));
    } else {
        const double expected = s.lanes[0].params.eta / std::abs(pr.den0);
        HSMC_COMPARE_NEAR(hrsmcRms / expected, 1, 0.1,
                          QString("HRSMC RMS %1, predicted %2").arg(hrsmcRms).arg(expected));
        // What remains is the smooth response to the disturbance: far below the square wave.
        QVERIFY2(hrfsmcRms < 0.25 * fuzzyPrediction,
                 qPrintable(QString("HRFSMC RMS %1 with no mismatch term, square wave would be %2")
                                .arg(hrfsmcRms)
                                .arg(fuzzyPrediction)));
    }
}

void TestSimulator::sameSeedSameTrace()
{
    Scenario s = Scenario::paper("pendubot");
    s.sim.seed = 42;
    Simulator a = makeSimulator(s);
    Simulator b = makeSimulator(s);
    const Trace ta = record(a, 2.0);
    const Trace tb = record(b, 2.0);
    QCOMPARE(ta[0].size(), tb[0].size());
    for (std::size_t l = 0; l < 2; ++l)
        for (std::size_t k = 0; k < ta[l].size(); ++k)
            QVERIFY2(sameBits(ta[l][k], tb[l][k]), qPrintable(QString("lane %1 row %2 differs").arg(l).arg(k)));
    QCOMPARE(csvText(ta, 2), csvText(tb, 2));
    // Reset is an assignment: the rerun is the same trace too.
    a.reset();
    const Trace again = record(a, 2.0);
    for (std::size_t l = 0; l < 2; ++l)
        for (std::size_t k = 0; k < ta[l].size(); ++k) QVERIFY(sameBits(ta[l][k], again[l][k]));
    QCOMPARE(csvText(ta, 2), csvText(again, 2));
}

void TestSimulator::differentSeedDiffers()
{
    Scenario s = Scenario::paper("pendubot");
    s.sim.seed = 1;
    Simulator a = makeSimulator(s);
    s.sim.seed = 2;
    Simulator b = makeSimulator(s);
    const Trace ta = record(a, 2.0), tb = record(b, 2.0);
    QVERIFY(ta[0][0].d != tb[0][0].d);
    QVERIFY(csvText(ta, 2) != csvText(tb, 2));
    // Both started from the same x0, so row 0's state agrees; the disturbance changes the rest.
    QVERIFY(ta[0][0].x == tb[0][0].x);
    QVERIFY(ta[0].back().x != tb[0].back().x);
}

void TestSimulator::zeroOrderHold_data()
{
    QTest::addColumn<QString>("plant");
    QTest::newRow("pendubot") << "pendubot";
    QTest::newRow("cart") << "cart-double-pendulum";
}

void TestSimulator::zeroOrderHold()
{
    // SPEC §6: row k holds x(t_k) and the u computed from it, held with d over [t_k, t_k + Ts).
    QFETCH(QString, plant);
    const Scenario s = Scenario::paper(plant.toStdString(), 5.0);
    Simulator sim = makeSimulator(s);
    const Trace trace = record(sim, 1.0);
    const Plant& pl = sim.plant();
    const double ts = s.sim.ts, h = ts / s.sim.substeps;
    boost::numeric::odeint::runge_kutta4<State> rk4;
    for (std::size_t l = 0; l < 2; ++l) {
        const SlidingModeController& ctl = sim.controller(l);
        for (std::size_t k = 0; k + 1 < trace[l].size(); ++k) {
            const Sample& r = trace[l][k];
            const ControlOutput u = ctl.compute(r.x, pl.dynamics(r.x));
            QCOMPARE(u.u, r.control.u);
            QCOMPARE(u.surfaces.Sn, r.control.surfaces.Sn);
            // Integrate x(t_k) with u_k and d_k held over one sample, RK4 with h = Ts/substeps.
            State x = r.x;
            auto rhs = [&](const State& y, State& dy, double) { pl.derivative(y, r.control.u, r.d, dy); };
            for (int j = 0; j < s.sim.substeps; ++j) rk4.do_step(rhs, x, r.t + j * h, h);
            const State& next = trace[l][k + 1].x;
            for (int j = 0; j < pl.states(); ++j)
                HSMC_COMPARE_NEAR(x[j], next[j], 1e-12 * (1 + std::abs(next[j])),
                                  QString("lane %1 row %2 x%3: %4 vs %5")
                                      .arg(l)
                                      .arg(k + 1)
                                      .arg(j + 1)
                                      .arg(x[j], 0, 'g', 17)
                                      .arg(next[j], 0, 'g', 17));
        }
    }
}

void TestSimulator::sampleTimes()
{
    Scenario s = Scenario::paper("pendubot");
    s.sim.ts = 2.5e-3;
    Simulator sim = makeSimulator(s);
    const Trace trace = record(sim, 1.0);
    // Rows t = 0, Ts, …, duration: 1 / 2.5e-3 + 1 = 401 rows, t_k = k·Ts.
    QCOMPARE(trace[0].size(), std::size_t(401));
    for (std::size_t k = 0; k < trace[0].size(); ++k) {
        HSMC_COMPARE_NEAR(trace[0][k].t, static_cast<double>(k) * 2.5e-3, 1e-12);
        QCOMPARE(trace[1][k].t, trace[0][k].t);
    }
    HSMC_COMPARE_NEAR(trace[0].back().t, 1.0, 1e-12);
    HSMC_COMPARE_NEAR(sim.time(), 1.0025, 1e-12);
}

void TestSimulator::disturbance_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<bool>("on");
    QTest::addColumn<double>("amplitude");
    QTest::newRow("pendubot paper 0.1") << "pendubot" << true << 0.1;
    QTest::newRow("cart 0.37") << "cart-double-pendulum" << true << 0.37;
    QTest::newRow("pendubot off") << "pendubot" << false << 0.1;
}

void TestSimulator::disturbance()
{
    // SPEC §6: d_i = A (2r − 1), r ~ U[0, 1), one draw per sample shared by every lane.
    QFETCH(QString, plant);
    QFETCH(bool, on);
    QFETCH(double, amplitude);
    Scenario s = Scenario::paper(plant.toStdString());
    s.sim.disturbance = on;
    s.sim.amplitude = amplitude;
    Simulator sim = makeSimulator(s);
    const Trace trace = record(sim, 3.0);
    const int n = sim.plant().subsystems();
    double sum = 0, sumSq = 0;
    std::size_t count = 0, changes = 0;
    for (std::size_t k = 0; k < trace[0].size(); ++k) {
        const SubVec& d = trace[0][k].d;
        QVERIFY(d == trace[1][k].d);  // the same sequence for both controllers
        for (int i = 0; i < kMaxSubsystems; ++i) {
            if (i >= n || !on) {
                QCOMPARE(d[i], 0.0);
                continue;
            }
            QVERIFY2(d[i] >= -amplitude && d[i] <= amplitude, qPrintable(QString("d%1 = %2").arg(i + 1).arg(d[i])));
            sum += d[i];
            sumSq += d[i] * d[i];
            ++count;
            if (k > 0 && d[i] != trace[0][k - 1].d[i]) ++changes;
        }
    }
    if (on) {
        // Uniform on [−A, A): mean 0, RMS A/√3. With 3001·n ≥ 6000 draws the mean's standard error
        // is A/√3/√6000 ≈ 0.0075 A, so 0.02 A is about three of them (a fixed seed: deterministic).
        const double mean = sum / static_cast<double>(count), rms = std::sqrt(sumSq / static_cast<double>(count));
        HSMC_COMPARE_NEAR(mean, 0.0, 0.02 * amplitude, QString("mean %1").arg(mean));
        HSMC_COMPARE_NEAR(rms / (amplitude / std::sqrt(3.0)), 1, 0.05, QString("rms %1").arg(rms));
        QVERIFY(changes > count * 99 / 100);  // a new value every sample
    }
}

void TestSimulator::disturbanceSequence()
{
    // Switching the disturbance off draws as many numbers as on, so it does not shift the sequence.
    Disturbance a(7), b(7);
    (void)a.next(3, 0.1, true);
    QCOMPARE(b.next(3, 0.1, false), SubVec{});
    QCOMPARE(a.next(3, 0.1, true), b.next(3, 0.1, true));
    // Amplitude scales the same draws.
    Disturbance c(9), e(9);
    const SubVec small = c.next(2, 0.1, true), big = e.next(2, 1.0, true);
    for (int i = 0; i < 2; ++i) HSMC_COMPARE_NEAR(big[i], 10 * small[i], 1e-15);
}

void TestSimulator::divergenceStops_data()
{
    QTest::addColumn<State>("x0");
    QTest::addColumn<double>("k");
    QTest::addColumn<double>("ts");
    QTest::addColumn<bool>("rowsExpected");
    // |x1| = 2000 > 1e3 at t = 0: stopped before the first row.
    QTest::newRow("huge x0") << State{2000, 0, 0, 0, 0, 0} << 3.687 << 1e-3 << false;
    // Sampled reaching: S_{k+1} ≈ (1 − k Ts) S_k, unstable for k Ts > 2 (here 3).
    QTest::newRow("k Ts = 3") << State{0.1, 0.1, -0.1, -0.2, 0, 0} << 3000.0 << 1e-3 << true;
    // k Ts = 90: the state overflows to inf/nan within a few samples; still no NaN row.
    QTest::newRow("k Ts = 90, overflows") << State{0.1, 0.1, -0.1, -0.2, 0, 0} << 3000.0 << 3e-2 << true;
}

void TestSimulator::divergenceStops()
{
    QFETCH(State, x0);
    QFETCH(double, k);
    QFETCH(double, ts);
    QFETCH(bool, rowsExpected);
    Scenario s = Scenario::paper("pendubot");
    s.x0 = x0;
    s.lanes[0].params.k = s.lanes[1].params.k = k;
    s.sim.ts = ts;
    // The divergence box itself: an envelope far outside it, so the links do not fall first
    // (falls are tst_falls' subject).
    s.sim.angleLimit = s.sim.trackLimit = 1e9;
    Simulator sim = makeSimulator(s);
    const Trace trace = record(sim, s.duration);
    QVERIFY2(sim.status() == RunStatus::Diverged, sim.message().c_str());
    QVERIFY2(QString::fromStdString(sim.message()).contains("diverged"), sim.message().c_str());
    QVERIFY(QString::fromStdString(sim.message()).contains("x"));
    QCOMPARE(!trace[0].empty(), rowsExpected);
    QVERIFY(trace[0].size() < 100);
    for (const auto& lane : trace)
        for (const Sample& r : lane) {
            QVERIFY(std::isfinite(r.control.u));
            for (int j = 0; j < 4; ++j) QVERIFY(std::isfinite(r.x[j]) && std::abs(r.x[j]) <= s.sim.divergenceLimit);
        }
    // Stopped stays stopped.
    std::vector<Sample> rows(2);
    QVERIFY(!sim.step(rows));
}

void TestSimulator::singularStops()
{
    // lambda1 = −b2(0)/b1(0) makes Σ alpha_i b_i = 0 at x0 = 0: the law is singular there.
    Scenario s = Scenario::paper("pendubot");
    const Dynamics fb0 = makePlant("pendubot")->dynamics(State{});
    s.lanes[0].params.lambda[0] = -fb0.b[1] / fb0.b[0];
    s.x0 = State{};
    Simulator sim = makeSingle(s, 0);
    std::vector<Sample> rows(1);
    QVERIFY(!sim.step(rows));
    QVERIFY(sim.status() == RunStatus::Singular);
    QVERIFY2(QString::fromStdString(sim.message()).contains("singular"), sim.message().c_str());
}

void TestSimulator::controlledStepperAgrees()
{
    // Before the surface is reached sgn(S_n) is the same for both integrators, so the traces
    // agree to integration accuracy; afterwards compare stable quantities only.
    Scenario s = Scenario::paper("pendubot");
    Simulator rk4 = makeSimulator(s);
    s.sim.integrator = Integrator::Controlled;
    Simulator ck = makeSimulator(s);
    const Trace a = record(rk4, s.duration), b = record(ck, s.duration);
    QVERIFY(ck.status() == RunStatus::Running);
    for (std::size_t l = 0; l < 2; ++l) {
        std::size_t k = 0;
        for (; k < a[l].size() && std::abs(a[l][k].control.surfaces.Sn) > 1e-3; ++k)
            for (int j = 0; j < 4; ++j)
                HSMC_COMPARE_NEAR(a[l][k].x[j], b[l][k].x[j], 1e-9,
                                  QString("lane %1 t = %2 x%3 differs by %4")
                                      .arg(l)
                                      .arg(a[l][k].t)
                                      .arg(j + 1)
                                      .arg(a[l][k].x[j] - b[l][k].x[j]));
        QVERIFY2(k > 50, qPrintable(QString("transient of only %1 samples").arg(k)));
        for (int j = 0; j < 4; j += 2) QVERIFY(maxAbs(b[l], j, s.duration - 1) < 5e-3);
        HSMC_COMPARE_NEAR(rmsLastSecond(a[l], s.sim.ts) / rmsLastSecond(b[l], s.sim.ts), 1, 0.1);
    }
}

void TestSimulator::changingTsKeepsTimeContinuous()
{
    Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSimulator(s);
    std::vector<Sample> rows(2);
    std::vector<double> t;
    for (int k = 0; k < 250; ++k) {
        QVERIFY(sim.step(rows));
        t.push_back(rows[0].t);
    }
    SimulationConfig c = sim.config();
    c.ts = 2e-3;
    sim.setConfig(c);
    HSMC_COMPARE_NEAR(sim.time(), 0.25, 1e-12);
    for (int k = 0; k < 100; ++k) {
        QVERIFY(sim.step(rows));
        t.push_back(rows[0].t);
    }
    c.ts = 5e-4;
    sim.setConfig(c);
    for (int k = 0; k < 100; ++k) {
        QVERIFY(sim.step(rows));
        t.push_back(rows[0].t);
    }
    // 0 … 0.249 every 1 ms, 0.25 … 0.448 every 2 ms, 0.45 … 0.4995 every 0.5 ms.
    for (int k = 0; k < static_cast<int>(t.size()); ++k) {
        const double expected = k < 250 ? k * 1e-3 : k < 350 ? 0.25 + (k - 250) * 2e-3 : 0.45 + (k - 350) * 5e-4;
        HSMC_COMPARE_NEAR(t[k], expected, 1e-12,
                          QString("row %1: t = %2, expected %3").arg(k).arg(t[k], 0, 'g', 17).arg(expected));
    }
}

void TestSimulator::editsApplyAtNextStep()
{
    Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSimulator(s);
    std::vector<Sample> rows(2);
    for (int k = 0; k < 10; ++k) QVERIFY(sim.step(rows));
    ControllerParams p = s.lanes[0].params;
    p.k = 7.0;
    sim.setParams(0, p);
    QVERIFY(sim.step(rows));
    QCOMPARE(sim.controller(0).params().k, 7.0);
    const ControlOutput u = sim.controller(0).compute(rows[0].x, sim.plant().dynamics(rows[0].x));
    QCOMPARE(rows[0].control.u, u.u);
    QCOMPARE(sim.controller(1).params().k, s.lanes[1].params.k);
}

void TestSimulator::invalidEditsRefused()
{
    Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSimulator(s);
    ControllerParams bad = s.lanes[0].params;
    bad.k = -1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sim.setParams(0, bad));
    QCOMPARE(sim.controller(0).params().k, s.lanes[0].params.k);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sim.setParams(5, s.lanes[0].params));
    SimulationConfig c = sim.config();
    c.ts = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sim.setConfig(c));
    QCOMPARE(sim.config().ts, 1e-3);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sim.setInitialState(State{std::nan(""), 0, 0, 0, 0, 0}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sim.setInitialState(State{0, 0, 0, 0, 1, 0}));  // past 2n
    Scenario wrong = s;
    wrong.plant = "cart-double-pendulum";  // parameters for n = 2 on a 3-subsystem plant
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeSimulator(wrong));
}

void TestSimulator::tolerancesADoubleCannotResolveAreRefused_data()
{
    // A relative tolerance below double precision (~1.1e-16 per step) can never be met: the
    // controlled stepper would shrink its step for ever. Such settings are refused up front.
    QTest::addColumn<double>("absTol");
    QTest::addColumn<double>("relTol");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("1e-300 absolute") << 1e-300 << 1e-10 << false;
    QTest::newRow("1e-300 relative") << 1e-10 << 1e-300 << false;
    QTest::newRow("zero") << 0.0 << 1e-10 << false;
    QTest::newRow("infinite") << 1e-10 << std::numeric_limits<double>::infinity() << false;
    QTest::newRow("above 1") << 2.0 << 1e-10 << false;
    QTest::newRow("1e-15 both") << 1e-15 << 1e-15 << true;
    QTest::newRow("default") << 1e-10 << 1e-10 << true;
}

void TestSimulator::tolerancesADoubleCannotResolveAreRefused()
{
    QFETCH(double, absTol);
    QFETCH(double, relTol);
    QFETCH(bool, accepted);
    hsmc::core::SimulationConfig c;
    c.integrator = hsmc::core::Integrator::Controlled;
    c.absTol = absTol;
    c.relTol = relTol;
    const auto why = hsmc::core::validate(c);
    QCOMPARE(!why.has_value(), accepted);
    if (why) QVERIFY(why->find("tolerance") != std::string::npos);
}

void TestSimulator::tightestToleranceStillFinishes()
{
    // The tightest accepted tolerance on the paper's Pendubot: the run ends (ctest's timeout
    // would catch a stepper that never does), every sample on the 1 ms grid.
    auto s = hsmc::core::Scenario::paper("pendubot", 0.01);
    s.sim.integrator = hsmc::core::Integrator::Controlled;
    s.sim.absTol = s.sim.relTol = 1e-15;
    auto sim = hsmc::core::makeSimulator(s);
    int rows = 0;
    sim.run(0.05, [&](std::uint64_t, std::span<const hsmc::core::Sample>) { ++rows; });
    QCOMPARE(rows, 51);
    QVERIFY(sim.status() == hsmc::core::RunStatus::Running);
}

QTEST_APPLESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
