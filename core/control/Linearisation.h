// SPDX-License-Identifier: MIT
#pragma once
// The plant linearised at upright, x = 0, u = 0, d = 0: x' ≈ A x + B u in controller coordinates.
// Every plant is given by f(x), b(x) only (x'_{2i} = f_i + b_i u), so A comes from central
// differences of f: x'_{2i−1} = x_{2i} is exact (A has a 1 there), row 2i is ∂f_i/∂x_j, and
// B_{2i} = b_i(0) is exact. Step h = 1e-6: the truncation error is h²/6·|f'''| ≈ 1e-12·|f'''| and
// the rounding error ε·|f|/h, with f = O(h) near the equilibrium, is ≈ 1e-16 — far below the
// 1e-8 to which the Riccati solution is checked.
#include <Eigen/Core>

namespace hsmc::core {

class Plant;

struct LinearModel {
    Eigen::MatrixXd A;  ///< 2n × 2n
    Eigen::VectorXd B;  ///< 2n
};

class Linearisation {
public:
    static constexpr double kStep = 1e-6;
    /// A and B at x = 0; throws std::invalid_argument when x = 0 is not an equilibrium of the
    /// plant (|f_i(0)| above 1e-9) or f is not finite there.
    [[nodiscard]] static LinearModel atUpright(const Plant& plant);
};

}  // namespace hsmc::core
