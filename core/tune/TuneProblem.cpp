// SPDX-License-Identifier: MIT
#include "tune/TuneProblem.h"

#include <stdexcept>

namespace hsmc::core {

std::vector<pagmo::vector_double> TuneProblem::evaluate(const std::vector<pagmo::vector_double>& points) const
{
    if (!state_) throw std::logic_error("TuneProblem: evaluated without a tuning");
    State& s = *state_;
    std::vector<std::vector<ControllerParams>> candidates;
    candidates.reserve(points.size());
    for (const auto& u : points) candidates.push_back(s.space.applyLanes(u));
    const std::vector<CandidateCost> costs = s.evaluator.evaluateLanes(candidates);
    std::vector<pagmo::vector_double> out;
    out.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        Record r{points[i], {}, costs[i]};
        for (const auto& nv : s.space.decode(points[i])) r.values.push_back(nv.second);
        s.best = std::min(s.best, r.cost.cost);
        out.push_back(s.multiObjective ? r.cost.objectives : pagmo::vector_double{r.cost.cost});
        s.records.push_back(std::move(r));
    }
    if (s.progress) s.progress(s.records.size(), s.best);
    return out;
}

pagmo::vector_double TuneProblem::fitness(const pagmo::vector_double& x) const
{
    return evaluate({x}).front();
}

pagmo::vector_double TuneProblem::batch_fitness(const pagmo::vector_double& xs) const
{
    const std::size_t d = state_ ? state_->space.dimension() : 1;
    std::vector<pagmo::vector_double> points;
    for (std::size_t i = 0; i + d <= xs.size(); i += d)
        points.emplace_back(xs.begin() + static_cast<std::ptrdiff_t>(i),
                            xs.begin() + static_cast<std::ptrdiff_t>(i + d));
    pagmo::vector_double out;
    for (const auto& f : evaluate(points)) out.insert(out.end(), f.begin(), f.end());
    return out;
}

std::pair<pagmo::vector_double, pagmo::vector_double> TuneProblem::get_bounds() const
{
    const std::size_t d = state_ ? state_->space.dimension() : 1;
    return {pagmo::vector_double(d, 0.0), pagmo::vector_double(d, 1.0)};
}

pagmo::vector_double::size_type TuneProblem::get_nobj() const
{
    return state_ && state_->multiObjective ? state_->evaluator.cost().terms.size() : 1;
}

}  // namespace hsmc::core
