// SPDX-License-Identifier: MIT
#pragma once
// The product's optimiser setup on any pagmo problem: the pagmo algorithm tune() builds for a
// TuneAlgorithm, its population and generations from the evaluation budget (schedule), the
// seeding, and the initial population evaluated as one batch. tune() runs through it, so a test
// can check the very same setup on a problem whose optimum is known in closed form.
#include "tune/Tuner.h"

#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace hsmc::core {

/// The fitness of each decision vector, in order.
using BatchFitness = std::function<std::vector<pagmo::vector_double>(const std::vector<pagmo::vector_double>&)>;

/// The 32-bit seed pagmo takes, folded from the tuning's 64-bit seed.
[[nodiscard]] unsigned pagmoSeed(std::uint64_t seed);

/// Runs algorithm a on prob with schedule(a, budget): the initial population is `first` (points
/// the caller wants in it, e.g. the current gains), topped up with uniform points of a seeded
/// engine, all evaluated by one call of batch (empty: problem::fitness point by point); then the
/// algorithm evolves it for the scheduled generations. Returns the final population. Throws
/// std::invalid_argument when the budget buys no schedule (validate(TuneSetup) says so in words);
/// whatever the fitness throws (a cancel) goes through.
[[nodiscard]] pagmo::population runAlgorithm(const pagmo::problem& prob, TuneAlgorithm a, std::size_t budget,
                                             std::uint64_t seed, std::vector<pagmo::vector_double> first = {},
                                             const BatchFitness& batch = {});

}  // namespace hsmc::core
