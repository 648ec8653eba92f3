// SPDX-License-Identifier: MIT
// Numerical robustness as properties (SPEC §2 "never divide by ~0 silently", §6 stops).
//
// Hundreds of short runs with random gains (including lambda at and near the singular value
// where Σ alpha_i b_i(x0) = 0), random increasing fuzzy breakpoints and centres, Ts log-uniform in
// [1e-5, 0.05] s, random substeps/integrators, and initial states up to large angles and rates,
// over both plants and both controllers. Each run must either finish with every published sample
// finite, or stop with status Diverged/Fell/Singular and a message; a step never throws and never
// publishes a non-finite or singular sample. A singular law is reported (singular = true) and
// not divided by (u and its parts are exactly 0).
//
// The generator is a std::mt19937_64 with a fixed seed: a failing case reproduces, and its seed,
// index and every drawn value are printed with the failure.
#include "Near.h"
#include "control/ControllerParams.h"
#include "control/SlidingModeController.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"
#include "sim/Simulator.h"

#include <QElapsedTimer>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace hsmc::core;

namespace {

constexpr std::uint64_t kSeed = 0x48534d43'4c616221ULL;  // "HSMCLab!"
constexpr int kRuns = 1000;                              // simulator runs
constexpr int kLawCases = 20000;                         // direct evaluations of the law
constexpr const char* kPlants[] = {"pendubot", "cart-double-pendulum"};

class Draw {
public:
    explicit Draw(std::uint64_t seed) : gen_(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    std::uint64_t raw() { return gen_(); }

private:
    std::mt19937_64 gen_;
};

std::string str(double v)
{
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
}

std::string describe(const ControllerParams& p)
{
    std::string s;
    for (const auto& name : parameterNames(p.n)) s += name + "=" + str(*getParameter(p, name)) + " ";
    s += "mismatch=" + std::string(toString(p.mismatch));
    return s;
}

std::string describe(const Scenario& sc)
{
    std::string s = "plant=" + sc.plant + "\n  x0=";
    for (double v : sc.x0) s += str(v) + " ";
    s += "\n  ts=" + str(sc.sim.ts) + " substeps=" + std::to_string(sc.sim.substeps) +
         " integrator=" + (sc.sim.integrator == Integrator::Rk4 ? "rk4" : "controlled") + " tol=" + str(sc.sim.absTol) +
         " amplitude=" + str(sc.sim.amplitude) + " seed=" + std::to_string(sc.sim.seed) +
         " limit=" + str(sc.sim.divergenceLimit) + " angle_limit=" + str(sc.sim.angleLimit) +
         " track_limit=" + str(sc.sim.trackLimit);
    s += "\n  hrsmc: " + describe(sc.lanes[0].params) + "\n  hrfsmc: " + describe(sc.lanes[1].params);
    return s;
}

// lambda that makes Σ alpha_i b_i(x) = 0 (the last lambda solved from the others), so the law is
// singular at x; a relative jitter puts it just beside the singular value instead.
void placeNearSingular(ControllerParams& p, const Dynamics& fb, double jitter)
{
    // Σ alpha_i b_i = lambda_{n-1}·(Σ_{i<n} alpha'_i b_i) + b_n with alpha'_i = Π_{j=i}^{n-2} lambda_j.
    const int n = p.n;
    double inner = 0.0;
    for (int i = 0; i < n - 1; ++i) {
        double a = 1.0;
        for (int j = i; j < n - 2; ++j) a *= p.lambda[j];
        inner += a * fb.b[i];
    }
    if (inner == 0.0) return;
    const double star = -fb.b[n - 1] / inner;
    p.lambda[n - 2] = star * (1.0 + jitter);
}

ControllerParams randomParams(Draw& r, const Plant& plant, const State& x0)
{
    ControllerParams p = paperParams(plant, 0.01);
    const int n = p.n;
    for (int i = 0; i < n; ++i) {
        p.c[i] = r.chance(0.3) ? p.c[i] * r.uniform(0.5, 1.5) : r.logUniform(0.05, 50.0);
        p.dbar[i] = r.chance(0.2) ? 0.0 : r.uniform(0.0, 5.0);
    }
    for (int i = 0; i + 1 < n; ++i) {
        const double mag = r.logUniform(0.01, 20.0);
        p.lambda[i] = r.chance(0.2) ? -mag : mag;
    }
    // A third of the cases sit on or right beside a singular lambda (the Pendubot's lambda1 ≈
    // 1.896 at x = 0), at x0 or at the origin.
    const double which = r.uniform(0.0, 1.0);
    if (which < 0.33) {
        const double jitter = r.chance(0.3) ? 0.0 : (r.chance(0.5) ? 1.0 : -1.0) * r.logUniform(1e-12, 1e-2);
        placeNearSingular(p, plant.dynamics(r.chance(0.5) ? x0 : State{}), jitter);
    }
    p.k = r.chance(0.1) ? 0.0 : r.logUniform(1e-3, 100.0);
    p.eta = r.chance(0.1) ? 0.0 : r.logUniform(1e-3, 50.0);
    p.sScale = r.logUniform(1e-4, 100.0);
    p.mismatch = static_cast<MismatchTerm>(r.integer(0, 2));
    p.fuzzy.k1 = r.logUniform(1e-4, 10.0);
    // Random strictly increasing peaks: sorted draws, occasionally squeezed very close together.
    std::array<double, kFuzzySets> peaks{};
    const double spread = r.logUniform(1e-3, 10.0);
    for (double& v : peaks) v = r.uniform(-spread, spread);
    std::sort(peaks.begin(), peaks.end());
    for (int j = 1; j < kFuzzySets; ++j)
        if (!(peaks[j] > peaks[j - 1])) peaks[j] = std::nextafter(peaks[j - 1], 1e300);
    p.fuzzy.peaks = peaks;
    // Output centres y_j ≥ 0 (eta(S_n) ≥ 0; validate refuses negative ones), now and then exactly 0.
    for (double& y : p.fuzzy.centres) y = r.chance(0.1) ? 0.0 : r.uniform(0.0, 2.0);
    return p;
}

// controlledShare: the fraction of runs on the error-controlled Cash–Karp stepper (the rest RK4).
Scenario randomScenario(Draw& r, double controlledShare)
{
    Scenario sc = Scenario::paper(kPlants[r.integer(0, 1)]);
    const auto plant = makePlant(sc.plant, sc.plantParams);
    const int ns = plant->states();
    // Initial state: near the origin, moderate, or large angles/rates (positions up to ±π rad or
    // ±2 m, rates up to ±30 rad/s).
    const double scale = std::array{0.05, 0.5, 1.0}[r.integer(0, 2)];
    sc.x0 = State{};
    if (!r.chance(0.1)) {
        for (int j = 0; j < ns; ++j)
            sc.x0[j] = scale * ((j % 2 == 0) ? r.uniform(-3.14159, 3.14159) : r.uniform(-30.0, 30.0));
    }
    sc.lanes[0].params = randomParams(r, *plant, sc.x0);
    sc.lanes[1].params = randomParams(r, *plant, sc.x0);
    if (r.chance(0.3)) sc.lanes[1].params = sc.lanes[0].params;  // the same gains through both switching laws
    sc.sim.ts = r.logUniform(1e-5, 0.05);
    sc.sim.substeps = std::array{1, 1, 2, 4, 4, 10, 25}[r.integer(0, 6)];
    if (r.chance(controlledShare)) {
        sc.sim.integrator = Integrator::Controlled;
        sc.sim.absTol = sc.sim.relTol = r.logUniform(1e-10, 1e-4);
    }
    sc.sim.disturbance = r.chance(0.8);
    sc.sim.amplitude = r.chance(0.2) ? 0.0 : r.logUniform(1e-3, 2.0);
    sc.sim.seed = r.raw();
    sc.sim.divergenceLimit = r.chance(0.7) ? 1e3 : r.logUniform(5.0, 1e4);
    // The envelope is a setting too: the default (±π/2, ±1 m: large initial states fall at once),
    // a random one, or one so wide that the runs reach the large states the numerics must survive.
    const double envelope = r.uniform(0.0, 1.0);
    if (envelope > 0.4) {
        sc.sim.angleLimit = envelope > 0.7 ? 1e9 : r.logUniform(0.05, 10.0);
        sc.sim.trackLimit = envelope > 0.7 ? 1e9 : r.logUniform(0.05, 10.0);
    }
    return sc;
}

bool finite(const SubVec& v)
{
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

// The first non-finite field of a published sample, or empty.
std::string nonFinite(const Sample& s)
{
    if (!std::isfinite(s.t)) return "t";
    for (int j = 0; j < kMaxStates; ++j)
        if (!std::isfinite(s.x[j])) return "x" + std::to_string(j + 1);
    if (!finite(s.d)) return "d";
    const ControlOutput& c = s.control;
    const std::pair<const char*, double> scalars[] = {{"u", c.u},
                                                      {"uEquivalent", c.uEquivalent},
                                                      {"uReaching", c.uReaching},
                                                      {"uSwitching", c.uSwitching},
                                                      {"uMismatch", c.uMismatch},
                                                      {"eta", c.eta},
                                                      {"lumpedBound", c.lumpedBound},
                                                      {"denominator", c.denominator},
                                                      {"Sn", c.surfaces.Sn}};
    for (const auto& [name, v] : scalars)
        if (!std::isfinite(v)) return name;
    if (!finite(c.surfaces.s) || !finite(c.surfaces.layers) || !finite(c.surfaces.alpha)) return "surfaces";
    return {};
}

std::string caseHeader(std::uint64_t seed, int index)
{
    return "seed 0x" + QByteArray::number(static_cast<qulonglong>(seed), 16).toStdString() + " case " +
           std::to_string(index) + ": ";
}

}  // namespace

class TestProperties : public QObject {
    Q_OBJECT
private slots:
    void singularLambdaIsReportedNotDivided_data();
    void singularLambdaIsReportedNotDivided();
    void lawNeverDividesBySingular();
    void randomRunsStayFiniteOrStop_data();
    void randomRunsStayFiniteOrStop();
};

void TestProperties::singularLambdaIsReportedNotDivided_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    for (const char* plant : kPlants)
        for (const char* c : {"hrsmc", "hrfsmc"})
            QTest::newRow((std::string(plant) + " " + c).c_str())
                << QString::fromLatin1(plant) << QString::fromLatin1(c);
}

void TestProperties::singularLambdaIsReportedNotDivided()
{
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    Scenario s = Scenario::paper(plant.toStdString());
    const auto p = makePlant(s.plant, s.plantParams);
    const Dynamics fb0 = p->dynamics(State{});
    ControllerParams& cp = controller == "hrsmc" ? s.lanes[0].params : s.lanes[1].params;
    placeNearSingular(cp, fb0, 0.0);
    if (plant == "pendubot") {
        // The Pendubot's singular weight at the origin, lambda1 = −b2(0)/b1(0) ≈ 1.896 (next to the
        // paper's 1.826).
        HSMC_COMPARE_NEAR(cp.lambda[0], 1.896, 0.01);
    }
    s.x0 = State{};
    // x slightly off the origin: the state must be one where a component of the law is non-zero,
    // so "u == 0" proves the division was skipped, not that the numerator vanished.
    State x{};
    x[0] = 0.1;
    x[1] = -0.2;
    const auto law = makeController(controller.toStdString(), cp, *p);
    const ControlOutput at0 = law->compute(State{}, fb0);
    QVERIFY(at0.singular);
    QCOMPARE(at0.u, 0.0);
    QCOMPARE(at0.uEquivalent, 0.0);
    QCOMPARE(at0.uReaching, 0.0);
    QCOMPARE(at0.uSwitching, 0.0);
    QCOMPARE(at0.uMismatch, 0.0);
    HSMC_COMPARE_NEAR(at0.denominator, 0.0, cp.singularThreshold);

    // The same at a state where S_n ≠ 0, with b taken at the origin (the law's division is the only
    // thing that differs from a regular point).
    const ControlOutput atX = law->compute(x, fb0);
    QVERIFY(atX.singular);
    QVERIFY(atX.surfaces.Sn != 0.0);
    QCOMPARE(atX.u, 0.0);

    Simulator sim = makeSingle(s, controller == "hrsmc" ? 0 : 1);
    std::vector<Sample> rows(1);
    rows[0].t = -1.0;  // a marker: a refused step writes nothing
    QVERIFY(!sim.step(rows));
    QCOMPARE(rows[0].t, -1.0);
    QVERIFY(sim.status() == RunStatus::Singular);
    QVERIFY(!sim.message().empty());
    QVERIFY2(QString::fromStdString(sim.message()).contains("singular"), sim.message().c_str());
}

void TestProperties::lawNeverDividesBySingular()
{
    // The law alone at random states: singular exactly when |Σ alpha_i b_i| < threshold, and
    // then u and every part are 0; otherwise u·Σ alpha_i b_i reproduces the numerator.
    Draw r(kSeed ^ 0x1);
    int singular = 0;
    for (int i = 0; i < kLawCases; ++i) {
        const auto plant = makePlant(kPlants[i % 2], {});
        State x{};
        for (int j = 0; j < plant->states(); ++j) x[j] = (j % 2 == 0) ? r.uniform(-3.2, 3.2) : r.uniform(-50.0, 50.0);
        ControllerParams p = randomParams(r, *plant, x);
        if (r.chance(0.5)) placeNearSingular(p, plant->dynamics(x), r.chance(0.5) ? 0.0 : r.uniform(-1e-7, 1e-7));
        if (validate(p)) continue;  // a jitter can make lambda 0: not a usable parameter set
        const auto law = makeController(i % 4 < 2 ? "hrsmc" : "hrfsmc", p, *plant);
        const Dynamics fb = plant->dynamics(x);
        const ControlOutput out = law->compute(x, fb);
        const std::string where = caseHeader(kSeed ^ 0x1, i) + plant->id().data() + " " + describe(p);
        QVERIFY2(std::isfinite(out.denominator), where.c_str());
        const bool expectSingular = std::abs(out.denominator) < p.singularThreshold;
        QVERIFY2(out.singular == expectSingular, where.c_str());
        if (out.singular) {
            ++singular;
            QVERIFY2(out.u == 0.0 && out.uEquivalent == 0.0 && out.uReaching == 0.0 && out.uSwitching == 0.0 &&
                         out.uMismatch == 0.0,
                     where.c_str());
        } else {
            QVERIFY2(std::isfinite(out.u) && std::isfinite(out.eta), where.c_str());
        }
    }
    QVERIFY2(singular > 100, std::to_string(singular).c_str());  // the generator does reach the singular set
}

void TestProperties::randomRunsStayFiniteOrStop_data()
{
    QTest::addColumn<int>("runs");
    QTest::addColumn<double>("controlledShare");
    QTest::addColumn<quint64>("seed");
    QTest::newRow("mixed integrators") << kRuns << 0.25 << quint64{kSeed};
    QTest::newRow("controlled integrator") << kRuns / 4 << 1.0 << quint64{kSeed ^ 0x2};
}

void TestProperties::randomRunsStayFiniteOrStop()
{
    QFETCH(int, runs);
    QFETCH(double, controlledShare);
    QFETCH(quint64, seed);
    Draw r(seed);
    int finished = 0, diverged = 0, singular = 0, fell = 0;
    std::vector<Sample> rows(2);
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < runs; ++i) {
        const Scenario sc = randomScenario(r, controlledShare);
        const std::string where = caseHeader(seed, i) + describe(sc);
        if (auto why = validate(sc)) QFAIL((where + "\n  the generator made an invalid scenario: " + *why).c_str());
        Simulator sim = makeSimulator(sc);
        // A short run: up to 2000 samples, at least 50, about 0.05–1 s of simulated time.
        const double horizon = r.uniform(0.05, 1.0);
        const auto steps = std::clamp<long long>(std::llround(horizon / sc.sim.ts), 50, 2000);
        long long k = 0;
        try {
            for (; k < steps; ++k) {
                rows[0].t = rows[1].t = std::nan("");
                if (!sim.step(rows)) break;
                for (int lane = 0; lane < 2; ++lane) {
                    const std::string bad = nonFinite(rows[lane]);
                    if (!bad.empty())
                        QFAIL((where + "\n  sample " + std::to_string(k) + " lane " + std::to_string(lane) +
                               " published a non-finite " + bad)
                                  .c_str());
                    if (rows[lane].control.singular)
                        QFAIL((where + "\n  sample " + std::to_string(k) + " published a singular law").c_str());
                }
            }
        } catch (const std::exception& e) {
            QFAIL((where + "\n  step " + std::to_string(k) + " threw: " + e.what()).c_str());
        }
        if (k == steps) {
            QVERIFY2(sim.status() == RunStatus::Running, where.c_str());
            for (std::size_t lane = 0; lane < 2; ++lane)
                for (double v : sim.state(lane)) QVERIFY2(std::isfinite(v), where.c_str());
            ++finished;
        } else {
            const RunStatus st = sim.status();
            QVERIFY2(st == RunStatus::Diverged || st == RunStatus::Singular || st == RunStatus::Fell, where.c_str());
            QVERIFY2(!sim.message().empty(), where.c_str());
            // Stopped stays stopped, and writes nothing.
            rows[0].t = -1.0;
            QVERIFY2(!sim.step(rows) && rows[0].t == -1.0, where.c_str());
            if (st == RunStatus::Singular) {
                ++singular;
                // The lane that stopped really is singular at its state: the law says so, u = 0.
                bool someSingular = false;
                for (std::size_t lane = 0; lane < 2; ++lane) {
                    const ControlOutput c =
                        sim.controller(lane).compute(sim.state(lane), sim.plant().dynamics(sim.state(lane)));
                    if (c.singular) {
                        someSingular = true;
                        QVERIFY2(c.u == 0.0, where.c_str());
                    }
                }
                QVERIFY2(someSingular, where.c_str());
            } else if (st == RunStatus::Fell) {
                ++fell;
            } else {
                ++diverged;
            }
        }
    }
    qInfo("%d runs in %lld ms: %d finished, %d diverged, %d fell, %d singular", runs,
          static_cast<long long>(clock.elapsed()), finished, diverged, fell, singular);
    // The generator covers every outcome (otherwise the property says little).
    QVERIFY(finished > 0);
    QVERIFY(diverged > 0);
    QVERIFY(singular > 0);
    QVERIFY(fell > 0);
}

QTEST_APPLESS_MAIN(TestProperties)
#include "tst_properties.moc"
