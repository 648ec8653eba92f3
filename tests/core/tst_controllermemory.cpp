// SPDX-License-Identifier: MIT
// A controller with memory (a test-only law with an integrator) run by the Simulator: its memory
// lives in the simulator state, so reset zeroes it, a copy of the state carries it, and a replay
// from a copy is bit for bit the original run.
#include "CoreTestTypes.h"
#include "Near.h"
#include "control/Hrsmc.h"
#include "sim/Scenario.h"
#include "sim/Simulator.h"

#include <QtTest>

#include <cstring>

using namespace hsmc::core;

namespace {

// HRSMC plus an integral of the top surface: u = u_HRSMC − ki·z / Σ alpha_i b_i with
// z(t_k) = Σ_{j<k} Ts·S_n(t_j) (forward Euler), kept in memory entry 0.
class IntegralHrsmc final : public SlidingModeController {
public:
    IntegralHrsmc(const ControllerParams& p, double ki, int memory = 1)
        : SlidingModeController(p), ki_(ki), memory_(memory)
    {
    }
    [[nodiscard]] std::string_view id() const override { return "integral-hrsmc"; }
    [[nodiscard]] std::string_view displayName() const override { return "I-HRSMC"; }
    [[nodiscard]] double switchingGain(double) const override { return p_.eta; }
    [[nodiscard]] int memorySize() const override { return memory_; }
    [[nodiscard]] ControlOutput step(const State& x, const Dynamics& fb, ControllerMemory& memory,
                                     double ts) const override
    {
        ControlOutput out = compute(x, fb);
        if (out.singular) return out;
        const double z = memory.v[0];
        out.u -= ki_ * z / out.denominator;
        memory.v[0] = z + ts * out.surfaces.Sn;
        return out;
    }

private:
    double ki_;
    int memory_;
};

constexpr double kKi = 40.0;

// Lane 0 the integral law, lane 1 plain HRSMC, on the paper's Pendubot.
Simulator makeSim(const Scenario& s, int memory = 1)
{
    std::vector<std::unique_ptr<SlidingModeController>> lanes;
    lanes.push_back(std::make_unique<IntegralHrsmc>(s.lanes[0].params, kKi, memory));
    lanes.push_back(std::make_unique<Hrsmc>(s.lanes[0].params));
    return Simulator(makePlant(s.plant, s.plantParams), std::move(lanes), s.sim, s.x0);
}

using Trace = std::vector<std::array<Sample, 2>>;

Trace record(Simulator& sim, int samples)
{
    Trace t;
    std::vector<Sample> rows(2);
    for (int k = 0; k < samples; ++k) {
        if (!sim.step(rows)) break;
        t.push_back({rows[0], rows[1]});
    }
    return t;
}

bool same(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// The first row where two traces differ in t, x, u or d (any lane), or −1.
int firstDifference(const Trace& a, const Trace& b)
{
    if (a.size() != b.size()) return static_cast<int>(std::min(a.size(), b.size()));
    for (std::size_t k = 0; k < a.size(); ++k)
        for (int lane = 0; lane < 2; ++lane) {
            const Sample &p = a[k][lane], &q = b[k][lane];
            bool eq = same(p.t, q.t) && same(p.control.u, q.control.u);
            for (int j = 0; j < kMaxStates; ++j) eq = eq && same(p.x[j], q.x[j]);
            for (int i = 0; i < kMaxSubsystems; ++i) eq = eq && same(p.d[i], q.d[i]);
            if (!eq) return static_cast<int>(k);
        }
    return -1;
}

}  // namespace

class TestControllerMemory : public QObject {
    Q_OBJECT
private slots:
    void theLawReadsAndAdvancesItsMemory();
    void resetZeroesTheMemory();
    void aCopyOfTheStateReplaysExactly();
    void tooMuchMemoryIsRefused();
};

void TestControllerMemory::theLawReadsAndAdvancesItsMemory()
{
    const Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSim(s);
    QVERIFY(sim.memory(0) == ControllerMemory{});
    const Trace trace = record(sim, 800);
    QCOMPARE(trace.size(), std::size_t{800});
    // z_k = Σ_{j<k} Ts·S_n(t_j), summed here from the published samples in the same order.
    double z = 0.0;
    for (std::size_t k = 0; k < trace.size(); ++k) {
        const Sample& r = trace[k][0];
        const ControlOutput plain = sim.controller(1).compute(r.x, sim.plant().dynamics(r.x));
        // The published u is HRSMC's at the same state minus the integral term.
        HSMC_COMPARE_NEAR(r.control.u, plain.u - kKi * z / plain.denominator, 1e-12 * (1.0 + std::abs(plain.u)));
        z += s.sim.ts * r.control.surfaces.Sn;
    }
    QVERIFY(z != 0.0);
    QCOMPARE(sim.memory(0).v[0], z);
    for (int i = 1; i < kControllerMemory; ++i) QCOMPARE(sim.memory(0).v[i], 0.0);  // the entries it does not use
    QVERIFY(sim.memory(1) == ControllerMemory{});                                   // HRSMC keeps none
    // The integral changes the run: the lanes start alike and part once z ≠ 0.
    QCOMPARE(trace[0][0].control.u, trace[0][1].control.u);
    QVERIFY(trace[799][0].x != trace[799][1].x);
}

void TestControllerMemory::resetZeroesTheMemory()
{
    const Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSim(s);
    const Trace first = record(sim, 600);
    QVERIFY(sim.memory(0).v[0] != 0.0);
    sim.reset();
    QVERIFY(sim.memory(0) == ControllerMemory{});
    QCOMPARE(sim.sampleIndex(), std::uint64_t{0});
    const Trace again = record(sim, 600);
    QCOMPARE(firstDifference(first, again), -1);
}

void TestControllerMemory::aCopyOfTheStateReplaysExactly()
{
    const Scenario s = Scenario::paper("pendubot");
    Simulator sim = makeSim(s);
    (void)record(sim, 250);
    const SimulatorState copy = sim.state();  // mid-run, the integral well away from 0
    QVERIFY(copy.lanes[0].memory.v[0] != 0.0);
    const Trace original = record(sim, 500);

    // Back to the copy in the same simulator: the same 500 rows.
    sim.restore(copy);
    QCOMPARE(sim.sampleIndex(), std::uint64_t{250});
    QCOMPARE(firstDifference(original, record(sim, 500)), -1);

    // And in another simulator built alike (a study continuing from a saved state).
    Simulator other = makeSim(s);
    other.restore(copy);
    QCOMPARE(firstDifference(original, record(other, 500)), -1);

    // The memory is what makes the copy exact: the same state with the integral zeroed is
    // another run from the first sample on.
    SimulatorState forgetful = copy;
    forgetful.lanes[0].memory = ControllerMemory{};
    Simulator third = makeSim(s);
    third.restore(forgetful);
    QCOMPARE(firstDifference(original, record(third, 500)), 0);

    // A state of another lane count does not fit.
    std::vector<std::unique_ptr<SlidingModeController>> one;
    one.push_back(std::make_unique<Hrsmc>(s.lanes[0].params));
    Simulator single(makePlant("pendubot"), std::move(one), s.sim, s.x0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, single.restore(copy));
}

void TestControllerMemory::tooMuchMemoryIsRefused()
{
    const Scenario s = Scenario::paper("pendubot");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)makeSim(s, kControllerMemory + 1));
    (void)makeSim(s, kControllerMemory);  // exactly the room a lane has
}

QTEST_APPLESS_MAIN(TestControllerMemory)
#include "tst_controllermemory.moc"
