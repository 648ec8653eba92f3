// SPDX-License-Identifier: MIT
#pragma once
// Tuning a controller's gains with pagmo2: the free parameters (TuneSpace.h), the cost over the
// draws (TuneCost.h, TuneEvaluator.h), one of pagmo's algorithms with its population and
// generations from the evaluation budget, and a record of every evaluation.
//
// Deterministic: the same setup (seed included) gives the same record and the same best,
// bit for bit, whatever the thread count — pagmo's algorithms are seeded, and the threads only
// run the draws (or a generation's candidates × draws) of an evaluation batch side by side.
//
// Thread use: tune blocks its caller. progress is called on the caller's thread after each
// evaluation batch; cancel may be set from any thread (or a signal handler): the batch in flight
// is dropped and the result keeps every evaluation finished before it.
#include "tune/TuneEvaluator.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hsmc::core {

enum class TuneAlgorithm { Cmaes, Xnes, De, Sade, Pso, Sga, Nsga2 };
[[nodiscard]] std::string_view toString(TuneAlgorithm a);
[[nodiscard]] std::optional<TuneAlgorithm> tuneAlgorithmFromString(std::string_view s);
/// "cmaes, xnes, de, sade, pso, sga, nsga2"
[[nodiscard]] std::string tuneAlgorithmIds();

struct TuneSetup {
    Scenario base;         ///< the scenario tuned (its duration, disturbance, true plant)
    std::size_t lane = 0;  ///< the lane whose controller is tuned; the others are left out
    /// A second lane tuned together with lane, with shared surfaces (TuneSpace: the parameters both
    /// controllers read are one variable; each keeps its own switching parameters). Each draw runs
    /// both lanes on the same draw; the cost is the mean of the two lanes' costs (combineLanes).
    std::optional<std::size_t> sharedLane;
    std::vector<FreeRequest> free;
    CostSpec cost;                       ///< nsga2: exactly two terms, one objective each
    std::size_t robust = 0;              ///< draws; 0 = the nominal scenario alone
    std::vector<RandomVariable> random;  ///< the draws' distributions; empty = defaultDraws(base)
    TuneAlgorithm algorithm = TuneAlgorithm::Cmaes;
    std::size_t budget = 200;  ///< evaluations at most (the initial population included)
    std::uint64_t seed = 1;
    int threads = 0;  ///< 0 = one per core
};

/// The lanes a setup tunes: lane, then sharedLane when set.
[[nodiscard]] std::vector<std::size_t> tunedLanes(const TuneSetup& s);

/// The first thing wrong with the setup, in words; nullopt when it can run.
[[nodiscard]] std::optional<std::string> validate(const TuneSetup& s);

struct TuneEvaluation {
    std::size_t index = 0;       ///< 0, 1, … in the order evaluated
    std::vector<double> values;  ///< per TuneSpace::parameterNames
    CandidateCost cost;
};

struct TuneHooks {
    /// After each batch: evaluations done, the budget, the best cost so far.
    std::function<void(std::size_t done, std::size_t budget, double best)> progress;
    /// After each batch, just before progress, on the same thread: the evaluations it finished
    /// (a live view sees every evaluation without waiting for the result).
    std::function<void(std::span<const TuneEvaluation> batch)> evaluated;
    const std::atomic<bool>* cancel = nullptr;
};

struct TuneResult {
    std::vector<std::string> parameters;            ///< TuneSpace::parameterNames
    std::vector<std::pair<double, double>> bounds;  ///< per parameter: its range in the search box
    std::vector<TuneEvaluation> evaluations;        ///< every evaluation, in order
    std::size_t best = 0;                           ///< index of the lowest cost (nsga2: lowest weighted sum)
    std::vector<std::size_t> pareto;                ///< nsga2: the non-dominated evaluations, by objective 1
    Scenario tuned;                                 ///< the base with the best parameters in the tuned lane(s)
    std::size_t population = 0;
    std::size_t generations = 0;
    bool cancelled = false;
};

/// Runs the tuning; an error in words for a setup validate refuses (or a cancel before anything
/// was evaluated).
[[nodiscard]] std::variant<TuneResult, std::string> tune(const TuneSetup& setup, const TuneHooks& hooks = {});

/// The setup's base with evaluation i's parameters in the tuned lane, or lanes (the tuned preset of
/// any evaluation, e.g. a point of the Pareto front).
[[nodiscard]] Scenario evaluatedScenario(const TuneSetup& setup, const TuneResult& result, std::size_t i);

/// The population and generations a budget buys for an algorithm (population × (1 + generations)
/// ≤ budget); nullopt when the budget is below two populations.
struct TuneSchedule {
    std::size_t population = 0;
    std::size_t generations = 0;
};
[[nodiscard]] std::optional<TuneSchedule> schedule(TuneAlgorithm a, std::size_t budget);

}  // namespace hsmc::core
