// SPDX-License-Identifier: MIT
#include "control/Riccati.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hsmc::core {

CareSolution Riccati::solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::MatrixXd& Q, double R)
{
    const Eigen::Index N = A.rows();
    if (A.cols() != N || B.size() != N || Q.rows() != N || Q.cols() != N)
        throw std::invalid_argument("LQR: the matrices' sizes do not agree");
    if (!(R > 0.0) || !std::isfinite(R)) throw std::invalid_argument("LQR: the input weight R must be > 0");
    if (!A.allFinite() || !B.allFinite() || !Q.allFinite())
        throw std::invalid_argument("LQR: the linearisation or the weights are not finite");

    const Eigen::MatrixXd G = B * B.transpose() / R;  // B R⁻¹ Bᵀ
    Eigen::MatrixXd H(2 * N, 2 * N);
    H << A, -G, -Q, -A.transpose();

    Eigen::ComplexEigenSolver<Eigen::MatrixXd> eig(H, true);
    if (eig.info() != Eigen::Success)
        throw std::invalid_argument("LQR: the eigen-decomposition of the Hamiltonian did not converge");
    Eigen::MatrixXcd V(2 * N, N);
    Eigen::Index stable = 0;
    for (Eigen::Index j = 0; j < 2 * N; ++j) {
        if (eig.eigenvalues()[j].real() < 0.0) {
            if (stable == N) break;
            V.col(stable++) = eig.eigenvectors().col(j);
        }
    }
    // Eigenvalues on the imaginary axis: a mode that is neither stabilisable nor detectable
    // (e.g. an undriven, unweighted oscillation); there is no stabilising solution.
    if (stable != N)
        throw std::invalid_argument("LQR: the Hamiltonian has " + std::to_string(stable) + " stable eigenvalues, not " +
                                    std::to_string(N) +
                                    " — the linearisation is not stabilisable with these weights, or a weight is zero "
                                    "on an unstable mode the input cannot see");
    const Eigen::MatrixXcd V1 = V.topRows(N);
    const Eigen::MatrixXcd V2 = V.bottomRows(N);
    // X V1 = V2, i.e. V1ᵀ Xᵀ = V2ᵀ.
    Eigen::FullPivLU<Eigen::MatrixXcd> lu(V1.transpose());
    if (!lu.isInvertible() || lu.rcond() < 1e-13)
        throw std::invalid_argument(
            "LQR: the stable subspace is not the graph of a matrix (V1 is singular): "
            "the linearisation is not stabilisable, or Q is too small to see every unstable mode (give the "
            "positions a weight > 0)");
    // X = V2 V1⁻¹ is real and symmetric in exact arithmetic; drop the rounding's imaginary part
    // and asymmetry.
    const Eigen::MatrixXcd Xc = lu.solve(V2.transpose()).transpose();
    CareSolution out;
    out.X = 0.5 * (Xc.real() + Xc.real().transpose());
    out.K = (B.transpose() * out.X) / R;

    const Eigen::MatrixXd XGX = out.X * G * out.X;
    const Eigen::MatrixXd res = A.transpose() * out.X + out.X * A - XGX + Q;
    const double scale = Q.norm() + 2.0 * A.norm() * out.X.norm() + XGX.norm();
    out.residual = scale > 0.0 ? res.norm() / scale : res.norm();
    if (!(out.residual <= kTolerance)) {
        std::ostringstream why;
        why << "LQR: the Riccati solution's relative residual " << out.residual << " is above " << kTolerance
            << " (the weights are too far apart in scale; bring lqr_q and lqr_r closer)";
        throw std::invalid_argument(why.str());
    }
    const Eigen::MatrixXd closed = A - B * out.K;
    const Eigen::VectorXcd poles = closed.eigenvalues();
    out.slowest = poles.real().maxCoeff();
    if (!(out.slowest < 0.0)) {
        std::ostringstream why;
        why << "LQR: the closed loop is not stable (an eigenvalue of A − BK has real part " << out.slowest << ")";
        throw std::invalid_argument(why.str());
    }
    return out;
}

}  // namespace hsmc::core
