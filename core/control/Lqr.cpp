// SPDX-License-Identifier: MIT
#include "control/Lqr.h"

#include "plants/Plant.h"

#include <stdexcept>

namespace hsmc::core {

Lqr::Lqr(const ControllerParams& p, const Plant& plant)
    : SlidingModeController(p), model_(Linearisation::atUpright(plant))
{
    if (p.n != plant.subsystems())
        throw std::invalid_argument("LQR: the parameters are for " + std::to_string(p.n) + " subsystems, the " +
                                    std::string(plant.displayName()) + " has " + std::to_string(plant.subsystems()));
    setParams(p);
}

CareSolution Lqr::solveFor(const ControllerParams& p) const
{
    const Eigen::Index N = model_.A.rows();
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(N, N);
    for (Eigen::Index j = 0; j < N; ++j) Q(j, j) = p.lqr.q[static_cast<std::size_t>(j)];
    return Riccati::solve(model_.A, model_.B, Q, p.lqr.r);
}

void Lqr::setParams(const ControllerParams& p)
{
    if (auto why = validate(p)) throw std::invalid_argument(*why);
    if (2 * p.n != model_.A.rows()) throw std::invalid_argument("LQR: the parameters are for another plant");
    CareSolution s = solveFor(p);  // throws with the reason; nothing changed yet
    p_ = p;
    solution_ = std::move(s);
    gain_ = State{};
    for (Eigen::Index j = 0; j < solution_.K.size(); ++j) gain_[static_cast<std::size_t>(j)] = solution_.K(j);
}

ControlOutput Lqr::compute(const State& x, const Dynamics&) const
{
    ControlOutput out;
    out.surfaces = HierarchicalSurfaces::evaluate(p_, x);
    double u = 0.0;
    for (int j = 0; j < 2 * p_.n; ++j) u -= gain_[j] * x[j];
    out.u = u;
    return out;
}

}  // namespace hsmc::core
