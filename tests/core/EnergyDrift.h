// SPDX-License-Identifier: MIT
#pragma once
// The energy-conservation check both plant tests share: integrate the unforced, undisturbed plant
// with odeint's RK4 and report the worst |E(t) − E(0)| / scale seen. `energy` is the test's own
// energy formula (from SPEC), not the plant's, so the check is independent of the code under test.
#include "plants/Plant.h"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>

namespace hsmc::test {

/// Runs `steps` RK4 steps of size h from x0 (u = 0, d = 0), checking every `every` steps.
/// x0 is advanced to the final state so the caller can check that the plant really moved.
template <typename Energy>
double worstEnergyDrift(const core::Plant& plant, Energy&& energy, core::State& x, double h, int steps, int every,
                        double scale)
{
    const core::SubVec noD{};
    auto rhs = [&](const core::State& s, core::State& dx, double) { plant.derivative(s, 0.0, noD, dx); };
    boost::numeric::odeint::runge_kutta4<core::State> rk4;
    const double e0 = energy(x);
    double worst = 0.0;
    for (int k = 0; k < steps; ++k) {
        rk4.do_step(rhs, x, k * h, h);
        if (k % every == every - 1) worst = std::max(worst, std::abs(energy(x) - e0) / scale);
    }
    return worst;
}

}  // namespace hsmc::test
