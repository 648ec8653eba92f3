// SPDX-License-Identifier: MIT
// Robustness studies on the Pendubot (tests/common/PendubotGrids.h): 64 × 64 side-by-side 5 s runs
// through runBatch on every core, by the path runBatch picks (the SIMD kernel at the CPU's widest
// width) and by the scalar path in the same process, so every figure has its baseline beside it;
// and the 16 × 16 gains grid, the first coarse picture a study shows.
#include "BenchCommon.h"
#include "PendubotGrids.h"

#include "batch/BatchPath.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>

namespace {

using namespace hsmc;

// The kernel's results of each grid, kept for the scalar case of the same grid to compare with.
std::map<const std::vector<core::Scenario>*, std::vector<core::RunResult>> kernelResults;

// The largest |kernel − scalar| over every metric of every lane of every cell, and how many cells
// end with another verdict (status or stop sample).
void compareWithKernel(benchmark::State& st, const std::vector<core::Scenario>* cells,
                       const std::vector<core::RunResult>& scalar)
{
    const auto found = kernelResults.find(cells);
    if (found == kernelResults.end()) return;
    double largest = 0.0;
    std::size_t verdicts = 0;
    auto diff = [&](double a, double b) {
        if (std::isnan(a) && std::isnan(b)) return;
        largest = std::max(largest, std::isnan(a - b) ? INFINITY : std::abs(a - b));
    };
    for (std::size_t i = 0; i < scalar.size(); ++i) {
        const auto& k = found->second[i];
        const auto& s = scalar[i];
        if (k.status != s.status || k.samples != s.samples || k.lanes.size() != s.lanes.size()) {
            ++verdicts;
            continue;
        }
        for (std::size_t l = 0; l < s.lanes.size(); ++l) {
            const core::Metrics& a = k.lanes[l];
            const core::Metrics& b = s.lanes[l];
            for (int j = 0; j < core::kMaxStates; ++j) {
                diff(a.settlingTime[j], b.settlingTime[j]);
                diff(a.overshoot[j], b.overshoot[j]);
                diff(a.iae[j], b.iae[j]);
                diff(a.rmsXLastSecond[j], b.rmsXLastSecond[j]);
            }
            diff(a.peakAbsU, b.peakAbsU);
            diff(a.integralU2, b.integralU2);
            diff(a.chatteringIndex, b.chatteringIndex);
            diff(a.rmsULastSecond, b.rmsULastSecond);
        }
    }
    st.counters["max_diff"] = largest;
    st.counters["verdict_diff"] = static_cast<double>(verdicts);
}

void BM_Study(benchmark::State& st, const std::vector<core::Scenario>* cells, core::BatchPath path)
{
    std::size_t stopped = 0;
    double cpu = 0.0;
    std::vector<core::RunResult> results;
    for (auto _ : st) {
        const std::clock_t start = std::clock();  // CPU time of every thread of the process
        results = core::runBatchOn(*cells, core::BatchOptions{}, path);
        cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
        stopped = 0;
        for (const auto& r : results) stopped += r.finished() ? 0 : 1;
        benchmark::DoNotOptimize(results);
    }
    double simulated = 0.0;
    for (const auto& s : *cells) simulated += s.duration;
    st.counters["sim_s"] = simulated;
    st.counters["cpu_s"] = cpu;
    st.counters["stopped"] = static_cast<double>(stopped);
    if (path == core::BatchPath::Auto) kernelResults[cells] = results;
    if (path == core::BatchPath::Scalar) compareWithKernel(st, cells, results);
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
