// SPDX-License-Identifier: MIT
// sim/TruePlant: the plant the integrator advances versus the nominal model the controllers use.
// Every check is physics or theory: an ideal true plant is today's run bit for bit; the mass
// matrix reproduces the plant's kinetic energy and its input gain b; viscous friction dissipates
// exactly Σ b_i v_i²; a smooth Coulomb term keeps RK4 fourth order; saturation bounds the input;
// a first-order lag follows 1 − e^{−t/τ}; Gaussian noise has the stated moments; quantisation is
// a whole number of counts within half a count; a delay of N samples is a shift by N samples.
#include "CoreTestTypes.h"
#include "batch/RunAndMeasure.h"
#include "io/CsvWriter.h"
#include "sim/Scenario.h"
#include "sim/Signals.h"
#include "sim/TruePlant.h"

#include <QTest>

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

using namespace hsmc::core;

namespace {

struct Trace {
    std::vector<std::vector<Sample>> lanes;  // lanes[lane][k]
    RunStatus status = RunStatus::Running;
    std::string message;
};

Trace runTrace(const Scenario& s)
{
    Simulator sim = makeSimulator(s);
    Trace tr;
    tr.lanes.resize(s.lanes.size());
    sim.run(s.duration, [&](std::uint64_t, std::span<const Sample> rows) {
        for (std::size_t i = 0; i < rows.size(); ++i) tr.lanes[i].push_back(rows[i]);
    });
    tr.status = sim.status();
    tr.message = sim.message();
    return tr;
}

// Every number a sample carries, compared exactly (== on doubles: bit for bit but for ±0).
bool sameSample(const Sample& a, const Sample& b)
{
    const ControlOutput& p = a.control;
    const ControlOutput& q = b.control;
    return a.t == b.t && a.x == b.x && a.d == b.d && a.seen == b.seen && a.uApplied == b.uApplied && p.u == q.u &&
           p.uEquivalent == q.uEquivalent && p.uReaching == q.uReaching && p.uSwitching == q.uSwitching &&
           p.uMismatch == q.uMismatch && p.surfaces.s == q.surfaces.s && p.surfaces.layers == q.surfaces.layers &&
           p.surfaces.alpha == q.surfaces.alpha && p.surfaces.Sn == q.surfaces.Sn && p.eta == q.eta &&
           p.lumpedBound == q.lumpedBound && p.denominator == q.denominator && p.singular == q.singular;
}

void compareTraces(const Trace& a, const Trace& b)
{
    QCOMPARE(a.status, b.status);
    QCOMPARE(a.lanes.size(), b.lanes.size());
    for (std::size_t lane = 0; lane < a.lanes.size(); ++lane) {
        QCOMPARE(a.lanes[lane].size(), b.lanes[lane].size());
        for (std::size_t k = 0; k < a.lanes[lane].size(); ++k)
            if (!sameSample(a.lanes[lane][k], b.lanes[lane][k]))
                QFAIL(qPrintable(QString("lane %1 differs at sample %2").arg(lane).arg(k)));
    }
}

// A state away from upright with every rate non-zero (so every term of M(x) matters).
State probe(const Plant& plant, int i)
{
    std::mt19937_64 gen(static_cast<std::uint64_t>(100 + i));
    std::uniform_real_distribution<double> angle(-1.0, 1.0), rate(-3.0, 3.0);
    State x{};
    for (int j = 0; j < plant.states(); ++j) x[j] = j % 2 == 0 ? angle(gen) : rate(gen);
    return x;
}

State withoutRates(State x)
{
    for (int j = 1; j < kMaxStates; j += 2) x[j] = 0.0;
    return x;
}

using Rk4 = boost::numeric::odeint::runge_kutta4<State>;

// x(T) of the unforced, undisturbed true plant with friction, RK4 with step h.
State integrateFree(const Plant& plant, const Friction& friction, State x, double h, int steps)
{
    const SubVec noD{};
    auto rhs = [&](const State& s, State& dx, double) {
        plant.derivative(s, 0.0, noD, dx);
        addFriction(plant, friction, s, dx);
    };
    Rk4 rk4;
    for (int k = 0; k < steps; ++k) rk4.do_step(rhs, x, k * h, h);
    return x;
}

}  // namespace

class TestTruePlant : public QObject {
    Q_OBJECT

private slots:
    void plants_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart double pendulum") << "cart-double-pendulum";
    }

    // Zero error and every effect off: the run is the one without a true plant, sample for
    // sample, field for field. Also through the true plant's own step path: a plant built anew
    // with bit-identical parameters (an error of 1e-17 rounds 1 + e to 1) and a saturation that
    // never binds must give the same numbers too.
    void idealTruePlantIsBitForBit_data() { plants_data(); }
    void idealTruePlantIsBitForBit()
    {
        QFETCH(QString, plant);
        const Scenario today = Scenario::paper(plant.toStdString());
        const Trace reference = runTrace(today);
        QVERIFY(reference.lanes[0].size() > 1000);
        for (const Sample& s : reference.lanes[0]) {
            QCOMPARE(s.seen, s.x);
            QCOMPARE(s.uApplied, s.control.u);
        }

        Scenario zeros = today;
        for (const auto& p : makePlant(today.plant)->parameters()) zeros.truePlant.error[p.name] = 0.0;
        QVERIFY(zeros.truePlant.ideal());
        compareTraces(runTrace(zeros), reference);

        Scenario equal = today;
        equal.truePlant.error["g"] = 1e-17;
        equal.truePlant.uMax = 1e300;
        QVERIFY(!equal.truePlant.ideal());
        QVERIFY(1.0 + 1e-17 == 1.0);
        Simulator sim = makeSimulator(equal);
        QVERIFY(&sim.truePlant() != &sim.plant());  // a plant of its own, not the nominal one
        compareTraces(runTrace(equal), reference);

        // And the CSV of an ideal run has today's columns only.
        QCOMPARE(CsvWriter::columns(makePlant(today.plant)->subsystems()).back().substr(0, 1), std::string("d"));
    }

    // The mass matrix is the kinetic energy's (E(x) − E(x with the rates zeroed) = ½ ẋᵀ M ẋ, the
    // plant's energy being checked against the paper's formulas elsewhere), and M⁻¹ applied to the
    // input's generalised force is the plant's closed-form input gain b(x).
    void massMatrixIsTheKineticEnergysAndGivesB_data() { plants_data(); }
    void massMatrixIsTheKineticEnergysAndGivesB()
    {
        QFETCH(QString, plant);
        const auto p = makePlant(plant.toStdString());
        const int n = p->subsystems();
        for (int i = 0; i < 50; ++i) {
            const State x = probe(*p, i);
            const auto M = p->massMatrix(x);
            double kinetic = 0.0;
            for (int r = 0; r < n; ++r)
                for (int c = 0; c < n; ++c) kinetic += 0.5 * x[2 * r + 1] * M[n * r + c] * x[2 * c + 1];
            const double expected = p->energy(x) - p->energy(withoutRates(x));
            QVERIFY2(std::abs(kinetic - expected) <= 1e-12 * std::max(1.0, std::abs(expected)),
                     qPrintable(QString("kinetic %1 vs %2").arg(kinetic).arg(expected)));
            const SubVec b = p->dynamics(x).b;
            const SubVec a = p->forcedAcceleration(x, p->inputDirection());
            for (int j = 0; j < n; ++j) QVERIFY(std::abs(a[j] - b[j]) <= 1e-10 * std::max(1.0, std::abs(b[j])));
        }
    }

    // u = 0, d = 0, viscous friction only: dE/dt = Σ Q_i v_i = −Σ b_i v_i² (the power of the
    // friction forces), so E falls monotonically (to within the frictionless run's RK4 drift), and
    // E(T) − E(0) equals −∫ Σ b_i v_i² dt.
    void viscousFrictionDissipatesItsPower_data() { plants_data(); }
    void viscousFrictionDissipatesItsPower()
    {
        QFETCH(QString, plant);
        const auto p = makePlant(plant.toStdString());
        const int n = p->subsystems();
        Friction friction;
        for (int i = 0; i < n; ++i) friction.viscous[i] = p->stateUnit(2 * i) == "m" ? 0.5 : 2e-3;
        State x{};
        x[0] = 0.3;
        x[2] = -0.2;  // off upright: it falls and swings, every joint moving
        const double h = 1e-4;
        const int steps = 30000;  // 3 s
        const SubVec noD{};

        // The frictionless run's worst step-to-step energy change: RK4's own drift per step.
        double drift = 0.0;
        {
            State y = x;
            auto rhs = [&](const State& s, State& dx, double) { p->derivative(s, 0.0, noD, dx); };
            Rk4 rk4;
            double e = p->energy(y);
            for (int k = 0; k < steps; ++k) {
                rk4.do_step(rhs, y, k * h, h);
                const double e1 = p->energy(y);
                drift = std::max(drift, std::abs(e1 - e));
                e = e1;
            }
        }

        auto rhs = [&](const State& s, State& dx, double) {
            p->derivative(s, 0.0, noD, dx);
            addFriction(*p, friction, s, dx);
        };
        auto power = [&](const State& s) {
            double P = 0.0;
            for (int i = 0; i < n; ++i) P -= friction.viscous[i] * s[2 * i + 1] * s[2 * i + 1];
            return P;
        };
        Rk4 rk4;
        const double e0 = p->energy(x);
        double e = e0, dissipated = 0.0, worstRate = 0.0, scaleRate = 0.0;
        State prev = x, prevPrev = x;
        double ePrev = e0, ePrevPrev = e0;
        for (int k = 0; k < steps; ++k) {
            const double P0 = power(x);
            rk4.do_step(rhs, x, k * h, h);
            const double e1 = p->energy(x);
            QVERIFY2(e1 <= e + drift, qPrintable(QString("energy rose at step %1 by %2").arg(k).arg(e1 - e)));
            dissipated += 0.5 * h * (P0 + power(x));  // trapezoid
            // dE/dt at the previous step by central differences, against the friction's power there.
            if (k >= 1) {
                const double rate = (e1 - ePrevPrev) / (2.0 * h);
                worstRate = std::max(worstRate, std::abs(rate - power(prev)));
                scaleRate = std::max(scaleRate, std::abs(power(prev)));
            }
            prevPrev = prev;
            prev = x;
            ePrevPrev = ePrev;
            ePrev = e1;
            e = e1;
        }
        Q_UNUSED(prevPrev);
        QVERIFY(dissipated < -1e-3 * std::abs(e0) || dissipated < -1e-4);  // it really rubbed
        QVERIFY2(std::abs((e - e0) - dissipated) <= 1e-6 * std::abs(dissipated),
                 qPrintable(QString("ΔE %1, −∫Σ b v² dt %2").arg(e - e0).arg(dissipated)));
        QVERIFY2(worstRate <= 1e-4 * scaleRate,
                 qPrintable(QString("dE/dt off by %1 of %2").arg(worstRate).arg(scaleRate)));
    }

    // Coulomb friction F tanh(v / v_s) is smooth: RK4's global error still falls as h⁴ (halving h
    // divides it by 16), through the velocity reversals of a swinging pendulum.
    void smoothCoulombKeepsRk4FourthOrder_data() { plants_data(); }
    void smoothCoulombKeepsRk4FourthOrder()
    {
        QFETCH(QString, plant);
        const auto p = makePlant(plant.toStdString());
        const int n = p->subsystems();
        Friction friction;
        friction.smoothing = 0.05;
        for (int i = 0; i < n; ++i) {
            friction.viscous[i] = p->stateUnit(2 * i) == "m" ? 0.2 : 1e-3;
            friction.coulomb[i] = p->stateUnit(2 * i) == "m" ? 0.5 : 5e-3;
        }
        State x0{};
        x0[0] = 0.2;
        x0[2] = -0.1;
        const double T = 0.5;
        const State ref = integrateFree(*p, friction, x0, T / 64000, 64000);
        auto error = [&](int steps) {
            const State x = integrateFree(*p, friction, x0, T / steps, steps);
            double worst = 0.0;
            for (int j = 0; j < p->states(); ++j) worst = std::max(worst, std::abs(x[j] - ref[j]));
            return worst;
        };
        const double e1 = error(2000), e2 = error(4000), e3 = error(8000);
        const double r1 = e1 / e2, r2 = e2 / e3;
        qInfo("RK4 errors %g %g %g, ratios %g %g", e1, e2, e3, r1, r2);
        QVERIFY2(r1 > 12.0 && r1 < 20.0 && r2 > 12.0 && r2 < 20.0,
                 qPrintable(QString("error ratios %1, %2 (errors %3 %4 %5)").arg(r1).arg(r2).arg(e1).arg(e2).arg(e3)));
    }

    // |applied u| ≤ u_max at every sample, the limit binds (the controller asks for more), and
    // where it does not bind the plant receives the controller's u unchanged.
    void saturationBoundsTheAppliedInput_data() { plants_data(); }
    void saturationBoundsTheAppliedInput()
    {
        QFETCH(QString, plant);
        Scenario s = Scenario::paper(plant.toStdString());
        // Half the smaller of the lanes' largest |u| in the ideal run: a limit that binds in both.
        const Trace ideal = runTrace(s);
        double peak = 1e300;
        for (const auto& lane : ideal.lanes) {
            double lanePeak = 0.0;
            for (const Sample& x : lane) lanePeak = std::max(lanePeak, std::abs(x.control.u));
            peak = std::min(peak, lanePeak);
        }
        qInfo("u_max %g", 0.5 * peak);
        const double uMax = 0.5 * peak;
        s.truePlant.uMax = uMax;
        const Trace tr = runTrace(s);
        for (const auto& lane : tr.lanes) {
            QVERIFY(lane.size() > 100);
            int bound = 0;
            for (const Sample& x : lane) {
                QVERIFY(std::abs(x.uApplied) <= uMax);
                if (std::abs(x.control.u) > uMax) {
                    ++bound;
                    QCOMPARE(x.uApplied, std::copysign(uMax, x.control.u));
                } else {
                    QCOMPARE(x.uApplied, x.control.u);
                }
            }
            QVERIFY2(bound > 0, "the limit never bound: the test checks nothing");
        }
    }

    // Saturation hard enough that the command is +u_max or −u_max throughout [0, τ] is a step
    // into the lag: τ u_a' = u_max − u_a from u_a(0) = 0 gives u_a(τ) = u_max (1 − e^{−1}) =
    // 0.632 u_max. And at every sample the lag is the exact solution over one hold:
    // u_a(t_{k+1}) = v_k + (u_a(t_k) − v_k) e^{−Ts/τ}.
    void lagFollowsTheFirstOrderResponse()
    {
        Scenario s = Scenario::paper("pendubot");
        s.truePlant.uMax = 1e-3;
        s.truePlant.lag = 0.02;  // 20 samples of 1 ms
        s.duration = 0.5;
        const Trace tr = runTrace(s);
        const auto& lane = tr.lanes[0];
        QVERIFY(lane.size() > 21);
        const double sign = std::copysign(1.0, lane[0].control.u);
        for (int k = 0; k <= 20; ++k)
            QVERIFY2(sign * lane[k].control.u > 1e-3,
                     "the command was not a step over [0, τ]: the check would not hold");
        QCOMPARE(lane[0].uApplied, 0.0);
        QVERIFY(std::abs(lane[20].uApplied - sign * 1e-3 * (1.0 - std::exp(-1.0))) <= 1e-15);
        QVERIFY(std::abs(std::abs(lane[20].uApplied) / 1e-3 - 0.6321205588) < 1e-9);
        const double decay = std::exp(-s.sim.ts / s.truePlant.lag);
        for (std::size_t k = 0; k + 1 < lane.size(); ++k) {
            const double v = std::clamp(lane[k].control.u, -1e-3, 1e-3);
            QVERIFY(std::abs(lane[k + 1].uApplied - (v + (lane[k].uApplied - v) * decay)) <= 1e-15);
        }
    }

    // Noise on what the controller sees: seen − true has mean 0 and variance σ² per entry (bounds
    // at 5 standard errors: |mean| ≤ 5σ/√N; the sample variance within σ²(1 ± 5√(2/N))), every
    // lane sees the same draws, a seed reproduces it bit for bit and another seed changes it, and
    // the disturbance sequence is the one without noise.
    void noiseHasItsMomentsAndIsSharedAndSeeded()
    {
        Scenario s = Scenario::paper("pendubot");
        s.truePlant.measurement = Measurement::Noise;
        s.truePlant.noiseSigma = {1e-4, 2e-3, 1e-4, 2e-3, 0.0, 0.0};
        const Trace tr = runTrace(s);
        QVERIFY2(tr.lanes[0].size() > 4000, tr.message.c_str());
        const double N = static_cast<double>(tr.lanes[0].size());
        for (int j = 0; j < 4; ++j) {
            const double sigma = s.truePlant.noiseSigma[j];
            double sum = 0.0, sum2 = 0.0;
            for (const Sample& x : tr.lanes[0]) {
                const double e = x.seen[j] - x.x[j];
                sum += e;
                sum2 += e * e;
            }
            const double mean = sum / N;
            const double var = (sum2 - N * mean * mean) / (N - 1.0);
            QVERIFY2(std::abs(mean) <= 5.0 * sigma / std::sqrt(N),
                     qPrintable(QString("x%1 mean %2").arg(j + 1).arg(mean)));
            QVERIFY2(std::abs(var / (sigma * sigma) - 1.0) <= 5.0 * std::sqrt(2.0 / N),
                     qPrintable(QString("x%1 variance ratio %2").arg(j + 1).arg(var / (sigma * sigma))));
        }
        // The same draw for both lanes (up to the rounding of x + σz − x).
        const std::size_t common = std::min(tr.lanes[0].size(), tr.lanes[1].size());
        bool lanesDiffer = false;
        for (std::size_t k = 0; k < common; ++k) {
            for (int j = 0; j < 4; ++j) {
                const double e0 = tr.lanes[0][k].seen[j] - tr.lanes[0][k].x[j];
                const double e1 = tr.lanes[1][k].seen[j] - tr.lanes[1][k].x[j];
                QVERIFY(std::abs(e0 - e1) <= 1e-15);
            }
            lanesDiffer = lanesDiffer || tr.lanes[0][k].x != tr.lanes[1][k].x;
        }
        QVERIFY(lanesDiffer);            // different controllers, different states: the shared part is the noise
        compareTraces(runTrace(s), tr);  // a seed reproduces
        Scenario other = s;
        other.sim.seed = 2;
        const Trace tr2 = runTrace(other);
        QVERIFY(tr2.lanes[0][1].seen != tr.lanes[0][1].seen);
        // Noise has its own stream: the disturbance is the noiseless run's.
        Scenario quiet = s;
        quiet.truePlant = {};
        const Trace tq = runTrace(quiet);
        for (std::size_t k = 0; k < std::min(tq.lanes[0].size(), tr.lanes[0].size()); ++k)
            QCOMPARE(tq.lanes[0][k].d, tr.lanes[0][k].d);
    }

    // Encoders: each seen position is a whole number of counts (2π/counts for an angle, 1/counts
    // per metre for the cart) and within half a count of the true one; each seen rate is the
    // difference of two seen positions over Ts.
    void quantisationIsWholeCounts_data() { plants_data(); }
    void quantisationIsWholeCounts()
    {
        QFETCH(QString, plant);
        Scenario s = Scenario::paper(plant.toStdString());
        s.truePlant.measurement = Measurement::Quantised;
        s.truePlant.countsPerRev = 2000.0;
        s.truePlant.countsPerMetre = 5000.0;
        const auto p = makePlant(s.plant);
        const Trace tr = runTrace(s);
        for (const auto& lane : tr.lanes) {
            QVERIFY(lane.size() > 100);
            for (std::size_t k = 0; k < lane.size(); ++k) {
                for (int i = 0; i < p->subsystems(); ++i) {
                    const double q = p->stateUnit(2 * i) == "m" ? 1.0 / 5000.0 : 2.0 * std::numbers::pi / 2000.0;
                    const double counts = lane[k].seen[2 * i] / q;
                    QVERIFY(std::abs(counts - std::round(counts)) < 1e-6);
                    QVERIFY(std::abs(lane[k].seen[2 * i] - lane[k].x[2 * i]) <= 0.5 * q * (1 + 1e-9));
                    if (k > 0)
                        QVERIFY(std::abs(lane[k].seen[2 * i + 1] -
                                         (lane[k].seen[2 * i] - lane[k - 1].seen[2 * i]) / s.sim.ts) <= 1e-9);
                }
            }
        }
    }

    // A delay of N samples: the controller sees x(t_{k−N}) (x0 before the run had N samples), and
    // the plant receives u_{k−N} (nothing, 0, before the first command arrives).
    void delaysShiftByNSamples_data() { plants_data(); }
    void delaysShiftByNSamples()
    {
        QFETCH(QString, plant);
        Scenario s = Scenario::paper(plant.toStdString());
        s.truePlant.measurementDelay = 3;
        s.truePlant.actuationDelay = 2;
        s.duration = 1.0;
        const Trace tr = runTrace(s);
        for (const auto& lane : tr.lanes) {
            QVERIFY(lane.size() > 100);
            for (std::size_t k = 0; k < lane.size(); ++k) {
                QCOMPARE(lane[k].seen, k < 3 ? s.x0 : lane[k - 3].x);
                QCOMPARE(lane[k].uApplied, k < 2 ? 0.0 : lane[k - 2].control.u);
            }
        }
    }

    // A +10 % error on a mass (the cart's m1, the Pendubot's θ1… its masses are lumped in θ) is a
    // different plant: the trajectory changes. The controller has no model of the error; what is
    // left is an input-gain and drift mismatch the switching term bounds, so the paper case
    // still settles (the asserted outcome: the run finishes and ends near upright).
    void massErrorChangesTheTrajectory_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("parameter");
        QTest::newRow("cart m1 +10 %") << "cart-double-pendulum"
                                       << "m1";
        QTest::newRow("pendubot theta1 +10 %") << "pendubot"
                                               << "theta1";
    }
    void massErrorChangesTheTrajectory()
    {
        QFETCH(QString, plant);
        QFETCH(QString, parameter);
        const Scenario nominal = Scenario::paper(plant.toStdString());
        Scenario wrong = nominal;
        wrong.truePlant.error[parameter.toStdString()] = 0.10;
        Simulator sim = makeSimulator(wrong);
        const auto truth = sim.truePlant().parameters();
        for (const auto& p : truth)
            if (p.name == parameter.toStdString()) {
                double nominalValue = 0.0;
                for (const auto& q : sim.plant().parameters())
                    if (q.name == p.name) nominalValue = q.value;
                QCOMPARE(p.value, nominalValue * 1.1);
            }
        const Trace a = runTrace(nominal), b = runTrace(wrong);
        QVERIFY(a.lanes[0][200].x != b.lanes[0][200].x);
        QCOMPARE(b.status, RunStatus::Running);
        for (const auto& lane : b.lanes) {
            const State& end = lane.back().x;
            for (int j = 0; j < makePlant(nominal.plant)->states(); j += 2)
                QVERIFY2(std::abs(end[j]) < 0.05, qPrintable(QString("x%1 ends at %2").arg(j + 1).arg(end[j])));
        }
    }

    // With a parametric error and no other effect (d off), what the model misses is
    // Σ α_i [(f_true − f_nominal) + (b_true − b_nominal) u], evaluated here from two plants built
    // independently of the simulator at the sampled states.
    void effectiveMismatchIsTheModelsError_data() { massErrorChangesTheTrajectory_data(); }
    void effectiveMismatchIsTheModelsError()
    {
        QFETCH(QString, plant);
        QFETCH(QString, parameter);
        Scenario s = Scenario::paper(plant.toStdString());
        s.sim.disturbance = false;
        s.truePlant.error[parameter.toStdString()] = 0.2;
        const auto nominal = makePlant(s.plant);
        double value = 0.0;
        for (const auto& p : nominal->parameters())
            if (p.name == parameter.toStdString()) value = p.value;
        const auto truth = makePlant(s.plant, {{parameter.toStdString(), value * 1.2}});
        const Trace tr = runTrace(s);
        int nonZero = 0;
        for (const auto& lane : tr.lanes) {
            QVERIFY(lane.size() > 1000);
            for (std::size_t k = 0; k < lane.size(); k += 7) {
                const Sample& x = lane[k];
                const Dynamics fn = nominal->dynamics(x.x), ft = truth->dynamics(x.x);
                double expected = 0.0, scale = 0.0;
                for (int i = 0; i < nominal->subsystems(); ++i) {
                    const double a = x.control.surfaces.alpha[i];
                    expected += a * ((ft.f[i] - fn.f[i]) + (ft.b[i] - fn.b[i]) * x.control.u);
                    scale += std::abs(a) * (std::abs(ft.f[i]) + std::abs(ft.b[i] * x.control.u));
                }
                QVERIFY2(std::abs(x.effectiveMismatch - expected) <= 1e-9 * std::max(1.0, scale),
                         qPrintable(QString("k %1: %2 vs %3").arg(k).arg(x.effectiveMismatch).arg(expected)));
                nonZero += std::abs(expected) > 1e-6;
            }
        }
        QVERIFY(nonZero > 100);  // the error does show
    }

    // The law's Lyapunov argument with the mismatch it meets: the nominal law makes
    // Ṡ = −k S − (η + D) sgn S + d_eff, so wherever |d_eff| ≤ D, S Ṡ ≤ −k S² − η |S|. Ṡ is
    // evaluated here from the true plant's derivative (built independently) at each sample,
    // Ṡ = Σ α_i (c_i x_{2i} + x'_{2i}); the sgn mismatch term, d off, errors of +20 % and −10 %.
    void lyapunovHoldsWhileTheMismatchIsBounded_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart double pendulum") << "cart-double-pendulum";
    }
    void lyapunovHoldsWhileTheMismatchIsBounded()
    {
        QFETCH(QString, plant);
        Scenario s = Scenario::paper(plant.toStdString());
        s.sim.disturbance = false;
        const auto nominal = makePlant(s.plant);
        const auto params = nominal->parameters();
        s.truePlant.error[params[0].name] = 0.2;
        s.truePlant.error[params[1].name] = -0.1;
        const auto truth = makePlant(
            s.plant, {{params[0].name, params[0].value * 1.2}, {params[1].name, params[1].value * (1.0 - 0.1)}});
        const Trace tr = runTrace(s);
        const SubVec noD{};
        int checked = 0, outside = 0, violated = 0;
        for (std::size_t lane = 0; lane < tr.lanes.size(); ++lane) {
            const ControllerParams& p = s.lanes[lane].params;
            QVERIFY(p.mismatch == MismatchTerm::Sgn);
            for (const Sample& x : tr.lanes[lane]) {
                const double D = x.control.lumpedBound;
                const bool bounded = std::abs(x.effectiveMismatch) <= D;
                State dx{};
                truth->derivative(x.x, x.control.u, noD, dx);
                double Sdot = 0.0, scale = 0.0;
                for (int i = 0; i < nominal->subsystems(); ++i) {
                    const double a = x.control.surfaces.alpha[i];
                    Sdot += a * (p.c[i] * x.x[2 * i + 1] + dx[2 * i + 1]);
                    scale += std::abs(a) * (std::abs(p.c[i] * x.x[2 * i + 1]) + std::abs(dx[2 * i + 1]));
                }
                const double S = x.control.surfaces.Sn;
                const double bound = -p.k * S * S - x.control.eta * std::abs(S);
                if (!bounded) {
                    // Past the bound the argument says nothing; count where the inequality then fails.
                    ++outside;
                    violated += S * Sdot > bound + 1e-9 * std::abs(S) * std::max(1.0, scale);
                    continue;
                }
                QVERIFY2(S * Sdot <= bound + 1e-9 * std::abs(S) * std::max(1.0, scale),
                         qPrintable(QString("t %1: S Sdot %2 > %3").arg(x.t).arg(S * Sdot).arg(bound)));
                ++checked;
            }
        }
        qInfo("checked %d samples; %d with |d_eff| > D, of which %d break the inequality", checked, outside, violated);
        QVERIFY(checked > 500);
        // The bound is what the argument needs: beyond it the inequality does fail.
        QVERIFY(violated > 0);
    }

    // The controlled stepper integrates the same true plant (friction, the lag inside a sample):
    // over the first 50 ms, before any switching near S = 0, both integrators agree to within RK4's
    // own error at h = 0.25 ms (about 2e-6 on the fast, short-rod cart; friction or the lag left
    // out of one of them would differ by 0.02 to 0.07).
    void controlledStepperAgreesWithRk4_data() { plants_data(); }
    void controlledStepperAgreesWithRk4()
    {
        QFETCH(QString, plant);
        Scenario s = Scenario::paper(plant.toStdString());
        s.duration = 0.05;
        const auto p = makePlant(s.plant);
        for (int i = 0; i < p->subsystems(); ++i) {
            s.truePlant.friction.viscous[i] = p->stateUnit(2 * i) == "m" ? 0.5 : 1e-3;
            s.truePlant.friction.coulomb[i] = p->stateUnit(2 * i) == "m" ? 0.2 : 1e-3;
        }
        s.truePlant.lag = 0.003;
        s.truePlant.error[p->parameters().front().name] = 0.1;
        Scenario controlled = s;
        controlled.sim.integrator = Integrator::Controlled;
        const Trace a = runTrace(s), b = runTrace(controlled);
        QCOMPARE(a.lanes[0].size(), b.lanes[0].size());
        for (std::size_t lane = 0; lane < a.lanes.size(); ++lane) {
            const State& xa = a.lanes[lane].back().x;
            const State& xb = b.lanes[lane].back().x;
            for (int j = 0; j < p->states(); ++j)
                QVERIFY2(std::abs(xa[j] - xb[j]) <= 1e-5 * std::max(1.0, std::abs(xb[j])),
                         qPrintable(QString("x%1: %2 vs %3").arg(j + 1).arg(xa[j]).arg(xb[j])));
            QVERIFY(xa != s.x0);
        }
    }

    void describedForPeople()
    {
        const auto cart = hsmc::core::makePlant("cart-double-pendulum");
        hsmc::core::TruePlant t;
        QCOMPARE(QString::fromStdString(hsmc::core::describe(t, *cart)), QStringLiteral("the plant is its model"));
        t.error = {{"m1", 0.1}, {"l2", -0.05}};
        t.friction.viscous[2] = 0.5;
        t.uMax = 50.0;
        t.actuationDelay = 1;
        t.lag = 0.002;
        t.measurement = hsmc::core::Measurement::Quantised;
        t.countsPerRev = 16384.0;
        // The map orders the errors by name; friction names the coordinate it acts along.
        QCOMPARE(
            QString::fromStdString(hsmc::core::describe(t, *cart)),
            QStringLiteral("l2 \u2212"
                           "5 %, m1 +10 %; friction at %1; |u| \u2264 50 N; actuation delay 1 sample; "
                           "lag \u03c4 = 2 ms; encoders 16384 counts/rev")
                .arg(QString::fromUtf8(cart->jointKey(2).data(), static_cast<qsizetype>(cart->jointKey(2).size()))));
    }

    // Bad settings are refused with the setting's name, never clamped.
    void badSettingsAreRefused_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("words");
        QTest::newRow("unknown parameter") << 0 << "unknown parameter 'mass'";
        QTest::newRow("error at -100 %") << 1 << "relative error";
        QTest::newRow("negative friction") << 2 << "friction at joint1";
        QTest::newRow("friction past the joints") << 3 << "has 2 joints";
        QTest::newRow("zero smoothing") << 4 << "v_s";
        QTest::newRow("negative u_max") << 5 << "u_max";
        QTest::newRow("nan lag") << 6 << "lag";
        QTest::newRow("delay too long") << 7 << "delay";
        QTest::newRow("negative sigma") << 8 << "σ of x2";
        QTest::newRow("zero counts") << 9 << "counts";
        QTest::newRow("indefinite inertia") << 10 << "positive-definite";
    }
    void badSettingsAreRefused()
    {
        QFETCH(int, which);
        QFETCH(QString, words);
        Scenario s = Scenario::paper("pendubot");
        TruePlant& t = s.truePlant;
        switch (which) {
            case 0:
                t.error["mass"] = 0.1;
                break;
            case 1:
                t.error["theta1"] = -1.0;
                break;
            case 2:
                t.friction.viscous[0] = -0.1;
                break;
            case 3:
                t.friction.coulomb[2] = 0.1;
                break;
            case 4:
                t.friction.smoothing = 0.0;
                break;
            case 5:
                t.uMax = -1.0;
                break;
            case 6:
                t.lag = std::nan("");
                break;
            case 7:
                t.actuationDelay = kMaxDelaySamples + 1;
                break;
            case 8:
                t.noiseSigma[1] = -1.0;
                break;
            case 9:
                t.measurement = Measurement::Quantised;
                t.countsPerRev = 0.0;
                break;
            case 10:
                t.error["theta3"] = 1.0;
                break;  // θ3 = 0.019: θ1 θ2 = 3.3e-4 < θ3² = 3.6e-4
        }
        const auto why = validate(s);
        QVERIFY(why.has_value());
        QVERIFY2(QString::fromStdString(*why).contains(words), why->c_str());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeSimulator(s));
        const RunResult r = runAndMeasure(s);
        QCOMPARE(r.status, RunStatus::Refused);
    }

    // The catalogue and the CSV carry the true plant's signals only when asked to.
    void truePlantSignals()
    {
        const auto p = makePlant("cart-double-pendulum");
        const auto plain = signalCatalog(*p);
        const auto full = signalCatalog(*p, true);
        QCOMPARE(full.size(), plain.size() + 9);
        QCOMPARE(findSignal(plain, "u_applied"), -1);
        Sample s;
        s.uApplied = 2.5;
        s.seen[5] = 7.0;
        s.effectiveMismatch = -0.25;
        s.control.lumpedBound = 0.5;
        QCOMPARE(signalValue(s, full[findSignal(full, "d_eff")]), -0.25);
        QCOMPARE(signalValue(s, full[findSignal(full, "D")]), 0.5);
        QCOMPARE(signalValue(s, full[findSignal(full, "u_applied")]), 2.5);
        QCOMPARE(signalValue(s, full[findSignal(full, "y6")]), 7.0);
        QCOMPARE(QString::fromStdString(full[findSignal(full, "y5")].unit), QString("m"));
        std::ostringstream out;
        CsvWriter w(out, 3, {}, true);
        w.writeHeader();
        w.writeRow(s);
        QVERIFY(QString::fromStdString(out.str()).startsWith("t,x1"));
        QVERIFY(QString::fromStdString(out.str()).contains(",d3,u_applied,y1,y2,y3,y4,y5,y6,d_eff,D\n"));
        QVERIFY(QString::fromStdString(out.str()).contains(",2.5,0,0,0,0,0,7,-0.25,0.5\n"));
    }
};

QTEST_APPLESS_MAIN(TestTruePlant)
#include "tst_trueplant.moc"
