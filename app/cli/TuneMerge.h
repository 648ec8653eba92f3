// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli tune merge DIR… --out DIR`: combines independent restarts of `hsmc-cli tune` (each run
// with its own --seed and/or --algorithm into its own folder, e.g. DIR/restarts/K on a cluster) into
// DIR: tuned.json (the restart with the lowest best cost, byte for byte; the first named on a tie),
// pareto.csv (when some restart has a front: the non-dominated subset of the union of the
// restarts' fronts, every objective minimised, a first column naming the restart), restarts.csv
// (per restart: folder, seed, algorithm, evaluations, best cost) and report.md. A restart folder
// lacking tuned.json, evaluations.csv or report.md is named and nothing is written (kExitUsage).
#include <QStringList>

#include <vector>

namespace hsmc::app {

class TuneMerge {
public:
    /// args: what follows "tune merge". An exit code.
    static int run(const QStringList& args);
    /// Indices of the points not dominated by another (all coordinates minimised; equal points
    /// both kept): a dominates b when a ≤ b in every coordinate and a < b in one.
    [[nodiscard]] static std::vector<std::size_t> nonDominated(const std::vector<std::vector<double>>& points);
};

}  // namespace hsmc::app
