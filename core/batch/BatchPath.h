// SPDX-License-Identifier: MIT
#pragma once
// Which code runs a batch: the scalar runAndMeasure per item, or the SIMD kernel for the items it
// can do exactly (batch/PackRunner.h), at the widest vector width the CPU has. runBatch picks
// Auto; the tests and the benchmarks name a path to compare them. Chosen at run time, so a
// shipped build needs no -march: the AVX2 kernel is only called when the CPU reports AVX2.
//
// The environment variable HSMC_BATCH_PATH (scalar, sse2 or avx2) overrides Auto, for measuring;
// avx2 on a CPU without it runs sse2, and any other value is ignored.
#include "batch/Batch.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace hsmc::core {

enum class BatchPath {
    Auto,    ///< HSMC_BATCH_PATH if set, else the kernel at the CPU's widest width
    Scalar,  ///< runAndMeasure for every item (today's path)
    Sse2,    ///< the kernel at two lanes a vector (every x86-64 CPU)
    Avx2,    ///< the kernel at four lanes a vector (Sse2 on a CPU without AVX2)
};

/// Whether this CPU runs the AVX2 kernel.
[[nodiscard]] bool cpuHasAvx2();
/// The path Auto stands for here and now, and Avx2 turned into Sse2 on a CPU without it.
[[nodiscard]] BatchPath resolve(BatchPath path);

/// Sees every published sample of every item (item index, k, the selected lanes' rows); called
/// from the worker threads, one item's samples in order. For tests: the trajectories of two paths.
using BatchObserver = std::function<void(std::size_t item, std::uint64_t k, std::span<const Sample> rows)>;

/// runBatch on the named path (runBatch is runBatchOn(scenarios, options, BatchPath::Auto)).
[[nodiscard]] std::vector<RunResult> runBatchOn(std::span<const Scenario> scenarios, const BatchOptions& options,
                                                BatchPath path, const BatchObserver& observer = {});

}  // namespace hsmc::core
