// SPDX-License-Identifier: MIT
#include "control/Linearisation.h"

#include "plants/Plant.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hsmc::core {

LinearModel Linearisation::atUpright(const Plant& plant)
{
    const int n = plant.subsystems();
    const int N = 2 * n;
    const Dynamics at0 = plant.dynamics(State{});
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(at0.f[i]) || !std::isfinite(at0.b[i]) || std::abs(at0.f[i]) > 1e-9)
            throw std::invalid_argument("LQR: x = 0 is not an equilibrium of the " + std::string(plant.displayName()) +
                                        " (f" + std::to_string(i + 1) + "(0) = " + std::to_string(at0.f[i]) + ")");
    LinearModel m;
    m.A = Eigen::MatrixXd::Zero(N, N);
    m.B = Eigen::VectorXd::Zero(N);
    for (int i = 0; i < n; ++i) {
        m.A(2 * i, 2 * i + 1) = 1.0;
        m.B(2 * i + 1) = at0.b[i];
    }
    for (int j = 0; j < N; ++j) {
        State plus{}, minus{};
        plus[j] = kStep;
        minus[j] = -kStep;
        const Dynamics up = plant.dynamics(plus);
        const Dynamics down = plant.dynamics(minus);
        for (int i = 0; i < n; ++i) m.A(2 * i + 1, j) = (up.f[i] - down.f[i]) / (2.0 * kStep);
    }
    if (!m.A.allFinite()) throw std::invalid_argument("LQR: the linearisation is not finite");
    return m;
}

}  // namespace hsmc::core
