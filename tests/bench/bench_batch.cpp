// SPDX-License-Identifier: MIT
// Robustness studies on the Pendubot (tests/common/PendubotGrids.h): 64 × 64 side-by-side 5 s runs
// through runBatch on every core, by the path runBatch picks (the SIMD kernel at the CPU's widest
// width) and by the scalar path in the same process, so every figure has its baseline beside it;
// and the 16 × 16 gains grid, the first coarse picture a study shows.
#include "BenchCommon.h"
#include "PendubotGrids.h"

#include "batch/BatchPath.h"

#include <benchmark/benchmark.h>

namespace {

using namespace hsmc;

void BM_Study(benchmark::State& st, const std::vector<core::Scenario>* cells, core::BatchPath path)
{
    std::size_t fell = 0;
    for (auto _ : st) {
        auto results = core::runBatchOn(*cells, core::BatchOptions{}, path);
        fell = 0;
        for (const auto& r : results) fell += r.finished() ? 0 : 1;
        benchmark::DoNotOptimize(results);
    }
    double simulated = 0.0;
    for (const auto& s : *cells) simulated += s.duration;
    st.counters["sim_s"] = simulated;
    st.counters["stopped"] = static_cast<double>(fell);
}

const std::vector<core::Scenario> kGains64 = testing::pendubotGainsGrid(64);
const std::vector<core::Scenario> kRoa64 = testing::pendubotRoaGrid(64);
const std::vector<core::Scenario> kGains16 = testing::pendubotGainsGrid(16);

void study(const char* name, const std::vector<core::Scenario>* cells, core::BatchPath path)
{
    benchmark::RegisterBenchmark(name, BM_Study, cells, path)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
}

[[maybe_unused]] const bool kRegistered = [] {
    study("BM_Study/pendubot/gains-64x64", &kGains64, core::BatchPath::Auto);
    study("BM_Study/pendubot/gains-64x64/scalar", &kGains64, core::BatchPath::Scalar);
    study("BM_Study/pendubot/roa-64x64", &kRoa64, core::BatchPath::Auto);
    study("BM_Study/pendubot/roa-64x64/scalar", &kRoa64, core::BatchPath::Scalar);
    study("BM_Study/pendubot/coarse-16x16", &kGains16, core::BatchPath::Auto);
    study("BM_Study/pendubot/coarse-16x16/scalar", &kGains16, core::BatchPath::Scalar);
    study("BM_Study/pendubot/gains-64x64/sse2", &kGains64, core::BatchPath::Sse2);
    return true;
}();

}  // namespace
