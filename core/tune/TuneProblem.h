// SPDX-License-Identifier: MIT
#pragma once
// The tuning as a pagmo user-defined problem: the unit box of a TuneSpace, the cost (or, for a
// multi-objective algorithm, one objective per cost term) from a TuneEvaluator, and
// batch_fitness so that a generation's candidates × draws run in one batch. Every evaluation is
// recorded in the shared state (pagmo copies the problem; the copies share one record).
#include "tune/TuneEvaluator.h"
#include "tune/TuneSpace.h"

#include <pagmo/types.hpp>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hsmc::core {

class TuneProblem {
public:
    struct Record {
        std::vector<double> unit;    ///< the point in the unit box
        std::vector<double> values;  ///< the decoded parameters (TuneSpace::parameterNames)
        CandidateCost cost;
    };
    struct State {
        State(TuneSpace s, TuneEvaluator e, bool multi)
            : space(std::move(s)), evaluator(std::move(e)), multiObjective(multi)
        {
        }
        TuneSpace space;
        TuneEvaluator evaluator;
        bool multiObjective = false;
        std::vector<Record> records;
        double best = std::numeric_limits<double>::infinity();
        std::function<void(std::size_t done, double best)> progress;
    };

    TuneProblem() = default;  // pagmo needs it; a default problem is a one-dimensional placeholder
    explicit TuneProblem(std::shared_ptr<State> state) : state_(std::move(state)) {}

    [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const;
    [[nodiscard]] pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const;
    [[nodiscard]] bool has_batch_fitness() const { return true; }
    [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
    [[nodiscard]] pagmo::vector_double::size_type get_nobj() const;
    [[nodiscard]] std::string get_name() const { return "HSMC Lab gain tuning"; }

    /// Evaluates the unit-box points, records them and returns their fitness vectors.
    [[nodiscard]] std::vector<pagmo::vector_double> evaluate(const std::vector<pagmo::vector_double>& points) const;

private:
    std::shared_ptr<State> state_;
};

}  // namespace hsmc::core
