// SPDX-License-Identifier: MIT
// The tuning loop: pagmo's algorithms over a TuneProblem, through runAlgorithm
// (TuneAlgorithmRun.h, where the algorithms' settings live). The initial population (the base
// gains first, when they lie in the box, then uniform points) is evaluated as one batch; the
// algorithms whose pagmo implementation takes a batch evaluator (NSGA-II, generational PSO) get
// the problem's batch_fitness, the others evaluate candidate by candidate, each over all its
// draws in one batch.
#include "tune/Tuner.h"

#include "model/Format.h"
#include "tune/TuneAlgorithmRun.h"
#include "tune/TuneProblem.h"

#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <algorithm>
#include <cmath>

namespace hsmc::core {

namespace {

struct AlgorithmName {
    TuneAlgorithm algorithm;
    std::string_view id;
};
constexpr AlgorithmName kAlgorithms[] = {
    {TuneAlgorithm::Cmaes, "cmaes"}, {TuneAlgorithm::Xnes, "xnes"}, {TuneAlgorithm::De, "de"},
    {TuneAlgorithm::Sade, "sade"},   {TuneAlgorithm::Pso, "pso"},   {TuneAlgorithm::Sga, "sga"},
    {TuneAlgorithm::Nsga2, "nsga2"},
};

}  // namespace

std::string_view toString(TuneAlgorithm a)
{
    for (const AlgorithmName& n : kAlgorithms)
        if (n.algorithm == a) return n.id;
    return "?";
}

std::optional<TuneAlgorithm> tuneAlgorithmFromString(std::string_view s)
{
    for (const AlgorithmName& n : kAlgorithms)
        if (n.id == s) return n.algorithm;
    return std::nullopt;
}

std::string tuneAlgorithmIds()
{
    std::string out;
    for (const AlgorithmName& n : kAlgorithms) out += (out.empty() ? "" : ", ") + std::string(n.id);
    return out;
}

std::optional<TuneSchedule> schedule(TuneAlgorithm a, std::size_t budget)
{
    // About √budget individuals (generations ≈ population), at least 8 (DE's and SADE's variants
    // draw several distinct partners) and at most 40; NSGA-II needs a multiple of 4.
    std::size_t pop = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(std::sqrt(double(budget)))), 8, 40);
    if (a == TuneAlgorithm::Nsga2) pop = (pop + 3) / 4 * 4;
    if (budget < 2 * pop) return std::nullopt;
    return TuneSchedule{pop, budget / pop - 1};
}

std::optional<std::string> validate(const TuneSetup& s)
{
    if (auto why = validate(s.base)) return "the scenario: " + *why;
    if (s.lane >= s.base.lanes.size()) return std::string("the scenario has no such lane");
    if (s.sharedLane && (*s.sharedLane >= s.base.lanes.size() || *s.sharedLane == s.lane))
        return std::string("the lane tuned together with the first must be another lane of the scenario");
    if (s.cost.terms.empty()) return std::string("the cost has no term");
    for (const CostTerm& t : s.cost.terms)
        if (!std::isfinite(t.weight) || t.weight <= 0.0)
            return "cost weight of " + std::string(metricId(t.metric)) + " must be a finite number > 0";
    if (s.algorithm == TuneAlgorithm::Nsga2 && s.cost.terms.size() != 2)
        return "nsga2 tunes two objectives: give --cost exactly two terms (it has " +
               num(static_cast<int>(s.cost.terms.size())) + ")";
    if (!schedule(s.algorithm, s.budget)) {
        const std::size_t need = 2 * 8;  // two populations of the smallest size schedule gives
        return "a budget of " + num(static_cast<double>(s.budget)) + " evaluations is too small for " +
               std::string(toString(s.algorithm)) + " (at least " + num(static_cast<double>(need)) + ")";
    }
    if (s.robust > kMaxStudyCells)
        return "at most " + num(static_cast<double>(kMaxStudyCells)) + " draws (it has " +
               num(static_cast<double>(s.robust)) + ")";
    return std::nullopt;
}

std::variant<TuneResult, std::string> tune(const TuneSetup& setup, const TuneHooks& hooks)
{
    if (auto why = validate(setup)) return *why;
    Scenario lone = setup.base;
    lone.lanes.clear();
    std::vector<std::size_t> loneLanes;
    for (const std::size_t l : tunedLanes(setup)) {
        loneLanes.push_back(lone.lanes.size());
        lone.lanes.push_back(setup.base.lanes[l]);
    }
    auto space = TuneSpace::make(lone, loneLanes, setup.free);
    if (auto* why = std::get_if<std::string>(&space)) return *why;
    std::optional<StudySpec> draws;
    if (setup.robust > 0) {
        draws = drawStudy(lone, setup.random.empty() ? defaultDraws(lone) : setup.random, setup.robust, setup.seed);
        if (auto why = validate(*draws)) return "the draws: " + *why;
    }
    const bool multi = setup.algorithm == TuneAlgorithm::Nsga2;
    auto state = std::make_shared<TuneProblem::State>(
        std::get<TuneSpace>(std::move(space)),
        TuneEvaluator(lone, setup.cost, draws ? &*draws : nullptr, setup.threads, hooks.cancel), multi);
    if (hooks.progress || hooks.evaluated)
        state->progress = [&, reported = std::size_t{0}](std::size_t done, double best) mutable {
            if (hooks.evaluated) {
                std::vector<TuneEvaluation> batch;
                for (std::size_t i = reported; i < done; ++i)
                    batch.push_back({i, state->records[i].values, state->records[i].cost});
                reported = done;
                hooks.evaluated(batch);
            }
            if (hooks.progress) hooks.progress(done, setup.budget, best);
        };
    const TuneSchedule plan = *schedule(setup.algorithm, setup.budget);
    const TuneProblem udp(state);
    const pagmo::problem prob{udp};

    TuneResult result;
    result.parameters = state->space.parameterNames();
    for (const std::string& name : result.parameters) result.bounds.push_back(state->space.parameterBounds(name));
    result.population = plan.population;
    result.generations = plan.generations;
    try {
        // The initial population in one batch: the base gains (when inside the box), then uniform points.
        std::vector<pagmo::vector_double> first;
        if (auto base = state->space.encodeBase()) first.push_back(*base);
        (void)runAlgorithm(prob, setup.algorithm, setup.budget, setup.seed, std::move(first),
                           [&](const std::vector<pagmo::vector_double>& xs) { return udp.evaluate(xs); });
    } catch (const TuneCancelled&) {
        result.cancelled = true;
    }
    if (state->records.empty()) return std::string("stopped before any evaluation finished");

    for (std::size_t i = 0; i < state->records.size(); ++i) {
        TuneProblem::Record& r = state->records[i];
        result.evaluations.push_back({i, std::move(r.values), std::move(r.cost)});
    }
    const auto& ev = result.evaluations;
    // The lowest cost; the earliest of equals (a stable choice).
    for (std::size_t i = 1; i < ev.size(); ++i)
        if (ev[i].cost.cost < ev[result.best].cost.cost) result.best = i;
    if (multi) {
        std::vector<pagmo::vector_double> points;
        for (const TuneEvaluation& e : ev) points.push_back(e.cost.objectives);
        const auto fronts = std::get<0>(pagmo::fast_non_dominated_sorting(points));
        for (const auto i : fronts.front()) result.pareto.push_back(static_cast<std::size_t>(i));
        std::sort(result.pareto.begin(), result.pareto.end(), [&](std::size_t a, std::size_t b) {
            return ev[a].cost.objectives[0] != ev[b].cost.objectives[0]
                       ? ev[a].cost.objectives[0] < ev[b].cost.objectives[0]
                       : a < b;
        });
    }
    result.tuned = setup.base;
    const std::vector<ControllerParams> best = state->space.applyLanes(state->records[result.best].unit);
    const std::vector<std::size_t> lanes = tunedLanes(setup);
    for (std::size_t l = 0; l < lanes.size(); ++l) result.tuned.lanes[lanes[l]].params = best[l];
    return result;
}

std::vector<std::size_t> tunedLanes(const TuneSetup& s)
{
    std::vector<std::size_t> out{s.lane};
    if (s.sharedLane) out.push_back(*s.sharedLane);
    return out;
}

Scenario evaluatedScenario(const TuneSetup& setup, const TuneResult& result, std::size_t i)
{
    Scenario s = result.tuned;
    for (const std::size_t lane : tunedLanes(setup)) {
        ControllerParams& p = s.lanes[lane].params;
        p = setup.base.lanes[lane].params;
        // Each lane takes the values its controller reads (the shared ones: every lane).
        std::vector<std::pair<std::string, double>> values;
        for (std::size_t k = 0; k < result.parameters.size(); ++k)
            if (controllerReads(s.lanes[lane].controller, result.parameters[k]))
                values.emplace_back(result.parameters[k], result.evaluations.at(i).values[k]);
        // The values were decoded from a point of the valid box (TuneSpace): setting them cannot refuse.
        (void)setParameters(p, values);
    }
    return s;
}

}  // namespace hsmc::core
