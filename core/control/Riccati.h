// SPDX-License-Identifier: MIT
#pragma once
// The continuous-time algebraic Riccati equation of LQR,
//   AᵀX + XA − X B R⁻¹ Bᵀ X + Q = 0,
// solved through the stable invariant subspace of the Hamiltonian
//   H = [ A  −B R⁻¹ Bᵀ ; −Q  −Aᵀ ]:
// its N eigenvectors [V1; V2] with Re λ < 0 span the graph of X, so X = V2 V1⁻¹ (Laub's method,
// with a complex eigen-decomposition because Eigen has no ordered real Schur form). A direct
// method, so nothing can stop early: every answer is checked — the residual of the equation and
// the closed-loop eigenvalues of A − BK — and refused with a reason rather than returned wrong.
#include <Eigen/Core>

#include <string>

namespace hsmc::core {

struct CareSolution {
    Eigen::MatrixXd X;     ///< the stabilising solution, symmetric
    Eigen::RowVectorXd K;  ///< the gain R⁻¹ Bᵀ X (u = −K x)
    double residual = 0.0;  ///< ‖AᵀX + XA − XBR⁻¹BᵀX + Q‖_F / (‖Q‖_F + 2‖A‖_F‖X‖_F + ‖XBR⁻¹BᵀX‖_F)
    double slowest = 0.0;  ///< max Re λ(A − BK), 1/s (< 0)
};

class Riccati {
public:
    /// Largest relative residual accepted.
    static constexpr double kTolerance = 1e-8;

    /// The stabilising solution for A (N×N), B (N×1), Q (N×N, symmetric ≥ 0) and R > 0. Throws
    /// std::invalid_argument saying what failed (no stable subspace of dimension N, a singular
    /// V1, a residual above kTolerance, a closed loop that is not stable).
    [[nodiscard]] static CareSolution solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                                            const Eigen::MatrixXd& Q, double R);
};

}  // namespace hsmc::core
