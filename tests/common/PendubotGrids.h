// SPDX-License-Identifier: MIT
#pragma once
// The Pendubot grids the batch tests and benchmarks run (the robustness studies of the issue), as
// plain scenario lists: every cell a side-by-side run of the paper's case (HRSMC | HRFSMC, Ts = 1 ms,
// 4 RK4 substeps, 5 s) with its own disturbance seed (1 + cell index).
//   gains: c1 ∈ [4.5, 7] × k ∈ [1, 8] on both lanes, the paper's x0 — every run full length;
//   roa:   x1(0) × x3(0) ∈ [−0.2, 0.2]² rad with the paper's gains — about half of them fall.
#include "sim/Scenario.h"

#include <vector>

namespace hsmc::testing {

/// Value i of n evenly spaced from lo to hi (both included).
inline double gridValue(double lo, double hi, int i, int n)
{
    return n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
}

inline std::vector<core::Scenario> pendubotGainsGrid(int n)
{
    const core::Scenario base = core::Scenario::paper("pendubot");
    std::vector<core::Scenario> cells;
    cells.reserve(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            core::Scenario s = base;
            for (auto& lane : s.lanes) {
                lane.params.c[0] = gridValue(4.5, 7.0, i, n);
                lane.params.k = gridValue(1.0, 8.0, j, n);
            }
            s.sim.seed = 1 + cells.size();
            cells.push_back(s);
        }
    return cells;
}

inline std::vector<core::Scenario> pendubotRoaGrid(int n)
{
    const core::Scenario base = core::Scenario::paper("pendubot");
    std::vector<core::Scenario> cells;
    cells.reserve(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            core::Scenario s = base;
            s.x0 = {};
            s.x0[0] = gridValue(-0.2, 0.2, i, n);
            s.x0[2] = gridValue(-0.2, 0.2, j, n);
            s.sim.seed = 1 + cells.size();
            cells.push_back(s);
        }
    return cells;
}

}  // namespace hsmc::testing
