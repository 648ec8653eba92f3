// SPDX-License-Identifier: MIT
// The algorithms' settings live here, once, for tune() and for the tests that check them on
// problems with known optima. NSGA-II and generational PSO take a batch evaluator: the problem's
// own batch_fitness when it has one (the tuning's: a generation's candidates × draws in one
// batch, deterministic whatever the thread count), else pagmo's default.
#include "tune/TuneAlgorithmRun.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/default_bfe.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/utils/generic.hpp>

#include <stdexcept>
#include <string>

namespace hsmc::core {

namespace {

pagmo::bfe batchEvaluator(const pagmo::problem& prob)
{
    return prob.has_batch_fitness() ? pagmo::bfe{pagmo::member_bfe{}} : pagmo::bfe{pagmo::default_bfe{}};
}

pagmo::algorithm makeAlgorithm(const pagmo::problem& prob, TuneAlgorithm a, unsigned gens, unsigned seed)
{
    switch (a) {
        case TuneAlgorithm::Cmaes:
            // sigma0 on the unit box; force_bounds keeps every sample inside it.
            return pagmo::algorithm{pagmo::cmaes(gens, -1, -1, -1, -1, 0.3, 1e-9, 1e-9, false, true, seed)};
        case TuneAlgorithm::Xnes:
            return pagmo::algorithm{pagmo::xnes(gens, -1, -1, -1, 0.3, 1e-9, 1e-9, false, true, seed)};
        case TuneAlgorithm::De:
            return pagmo::algorithm{pagmo::de(gens, 0.8, 0.9, 2u, 1e-9, 1e-9, seed)};
        case TuneAlgorithm::Sade:
            return pagmo::algorithm{pagmo::sade(gens, 2u, 1u, 1e-9, 1e-9, false, seed)};
        case TuneAlgorithm::Pso: {
            pagmo::pso_gen pso(gens, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
            pso.set_bfe(batchEvaluator(prob));
            return pagmo::algorithm{pso};
        }
        case TuneAlgorithm::Sga:
            return pagmo::algorithm{
                pagmo::sga(gens, 0.9, 1.0, 0.1, 1.0, 2u, "exponential", "polynomial", "tournament", seed)};
        case TuneAlgorithm::Nsga2: {
            pagmo::nsga2 nsga2(gens, 0.95, 10.0, 0.1, 20.0, seed);
            nsga2.set_bfe(batchEvaluator(prob));
            return pagmo::algorithm{nsga2};
        }
    }
    return pagmo::algorithm{};
}

}  // namespace

unsigned pagmoSeed(std::uint64_t seed)
{
    return static_cast<unsigned>(seed ^ (seed >> 32));
}

pagmo::population runAlgorithm(const pagmo::problem& prob, TuneAlgorithm a, std::size_t budget, std::uint64_t seed,
                               std::vector<pagmo::vector_double> first, const BatchFitness& batch)
{
    const auto plan = schedule(a, budget);
    if (!plan)
        throw std::invalid_argument("a budget of " + std::to_string(budget) + " evaluations is too small for " +
                                    std::string(toString(a)));
    const unsigned s = pagmoSeed(seed);
    std::vector<pagmo::vector_double> xs = std::move(first);
    if (xs.size() > plan->population) xs.resize(plan->population);
    pagmo::detail::random_engine_type rng(s);
    while (xs.size() < plan->population) xs.push_back(pagmo::random_decision_vector(prob, rng));
    std::vector<pagmo::vector_double> fs;
    if (batch) {
        fs = batch(xs);
    } else {
        for (const auto& x : xs) fs.push_back(prob.fitness(x));
    }
    pagmo::population pop(prob, 0u, s);
    for (std::size_t i = 0; i < xs.size(); ++i) pop.push_back(xs[i], fs[i]);
    if (plan->generations == 0) return pop;
    pagmo::algorithm algo = makeAlgorithm(prob, a, static_cast<unsigned>(plan->generations), s);
    return algo.evolve(pop);
}

}  // namespace hsmc::core
