// SPDX-License-Identifier: MIT
// Core benchmarks: one control-law evaluation, one plant derivative, a 10 s side-by-side run,
// a 1000-run Monte-Carlo study on every core, and how closely the live simulation thread follows
// the wall clock at 1× (its "real-time ×" column is the real-time factor, ideally 1). Names are
// fixed so results compare over time.
#include "BenchCommon.h"
#include "sim/PaperCases.h"

#include "batch/Batch.h"
#include "sim/Scenario.h"
#include "sim/SimulationWorker.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

namespace {

using namespace hsmc;

// A state near the paper's initial state, where every term of the law is active.
core::State probeState(const core::Plant& plant)
{
    core::State x = core::paperCase(plant.id()).x0;
    for (int j = 0; j < plant.states(); ++j) x[j] *= 0.7;
    return x;
}

void BM_ControlLaw(benchmark::State& st, const char* plantId, const char* controllerId)
{
    const auto plant = core::makePlant(plantId);
    const auto controller = core::makeController(controllerId, core::paperParams(*plant, 0.01), *plant);
    core::State x = probeState(*plant);
    const core::Dynamics fb = plant->dynamics(x);
    for (auto _ : st) {
        benchmark::DoNotOptimize(x);
        auto out = controller->compute(x, fb);
        benchmark::DoNotOptimize(out);
    }
}

void BM_Derivative(benchmark::State& st, const char* plantId)
{
    const auto plant = core::makePlant(plantId);
    core::State x = probeState(*plant);
    core::State dx{};
    const core::SubVec d{0.01, -0.02, 0.03};
    for (auto _ : st) {
        benchmark::DoNotOptimize(x);
        plant->derivative(x, 0.3, d, dx);
        benchmark::DoNotOptimize(dx);
    }
}

// Both lanes of s side by side, from a fresh simulator each iteration.
void runSideBySide(benchmark::State& st, const core::Scenario& s)
{
    for (auto _ : st) {
        core::Simulator sim = core::makeSimulator(s);
        double sink = 0.0;
        sim.run(s.duration, [&](std::uint64_t, std::span<const core::Sample> rows) { sink += rows[1].control.u; });
        benchmark::DoNotOptimize(sink);
    }
    st.counters["sim_s"] = s.duration;
}

void BM_SideBySide(benchmark::State& st, const char* plantId)
{
    core::Scenario s = core::Scenario::paper(plantId, 0.01);
    s.duration = 10.0;
    runSideBySide(st, s);
}

// The same run on a realistic true plant: parameter errors, friction, actuator limit, delay and
// lag, and measurement noise (what the true plant costs over the ideal BM_SideBySide).
void BM_SideBySideTruePlant(benchmark::State& st, const char* plantId)
{
    core::Scenario s = core::Scenario::paper(plantId, 0.01);
    s.duration = 10.0;
    const auto plant = core::makePlant(plantId);
    s.truePlant.error[plant->parameters().front().name] = 0.1;
    for (int i = 0; i < plant->subsystems(); ++i) {
        s.truePlant.friction.viscous[i] = 1e-3;
        s.truePlant.friction.coulomb[i] = 1e-3;
    }
    s.truePlant.uMax = 100.0;
    s.truePlant.actuationDelay = 1;
    s.truePlant.lag = 0.002;
    s.truePlant.measurement = core::Measurement::Noise;
    for (int j = 0; j < plant->states(); ++j) s.truePlant.noiseSigma[j] = 1e-5;
    runSideBySide(st, s);
}

void BM_MonteCarlo(benchmark::State& st)
{
    const core::Scenario s = core::Scenario::paper("pendubot", 0.01);
    const auto items = core::seedSweep(s, 1000, 1);
    for (auto _ : st) {
        auto results = core::runBatch(items);
        benchmark::DoNotOptimize(results);
    }
    st.counters["sim_s"] = 1000 * s.duration;
}

// The simulation thread at 1× for ~2 s of wall time, drained every 16 ms like the lab's frame
// timer: simulated seconds per wall second (sim_s over the wall time) should be 1. (This was the
// last assertion of tests/ui/lab/tst_longrun; timing belongs here.)
void BM_RealTimeFactor(benchmark::State& st)
{
    using namespace std::chrono_literals;
    double simulated = 0.0;
    for (auto _ : st) {
        core::SimulationWorker worker;
        (void)worker.load(core::Scenario::paper("pendubot"));
        worker.setRate(1.0);
        worker.setDuration(std::nullopt);
        double first = -1.0, last = 0.0;
        auto drain = [&] {
            worker.drain([&](const core::SampleFrame& f) {
                if (first < 0.0) first = f.lane[0].t;
                last = f.lane[0].t;
            });
        };
        worker.run();
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < 2s) {
            std::this_thread::sleep_for(16ms);
            drain();
        }
        worker.pause();
        drain();
        simulated = last - (first < 0.0 ? 0.0 : first);
    }
    st.counters["sim_s"] = simulated;
}

}  // namespace

BENCHMARK_CAPTURE(BM_ControlLaw, pendubot / hrsmc, "pendubot", "hrsmc");
BENCHMARK_CAPTURE(BM_ControlLaw, pendubot / hrfsmc, "pendubot", "hrfsmc");
BENCHMARK_CAPTURE(BM_ControlLaw, cart - double - pendulum / hrsmc, "cart-double-pendulum", "hrsmc");
BENCHMARK_CAPTURE(BM_ControlLaw, cart - double - pendulum / hrfsmc, "cart-double-pendulum", "hrfsmc");
BENCHMARK_CAPTURE(BM_Derivative, pendubot, "pendubot");
BENCHMARK_CAPTURE(BM_Derivative, cart - double - pendulum, "cart-double-pendulum");
BENCHMARK_CAPTURE(BM_SideBySide, pendubot, "pendubot")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SideBySide, cart - double - pendulum, "cart-double-pendulum")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SideBySideTruePlant, pendubot, "pendubot")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SideBySideTruePlant, cart - double - pendulum, "cart-double-pendulum")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MonteCarlo)
    ->Name("BM_MonteCarlo/pendubot/1000")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_RealTimeFactor)
    ->Name("BM_RealTimeFactor/pendubot/1x")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
