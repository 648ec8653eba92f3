// SPDX-License-Identifier: MIT
#pragma once
// An evaluation of a plant's equations of motion that shares nothing with the plant's code: the
// test writes its Lagrangian L(q, q') out by hand (from the bodies' kinematics), and this header
// forms the Euler–Lagrange equations d/dt ∂L/∂q' − ∂L/∂q = Q by central differences and solves
// them for q''. Since d/dt ∂L/∂q' = H q'' + B q' with H = ∂²L/∂q'² and B = ∂²L/∂q'∂q,
//   q'' = H⁻¹ (Q + ∂L/∂q − B q').
// L is quadratic in q', so the differences across q' are exact up to rounding whatever their
// step; across q their error is O(hq²) (hq = 1e-4: relative errors about 1e-8).
#include <Eigen/Dense>

namespace hsmc::test {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

/// q'' from the Euler–Lagrange equations of L at (q, v = q') under generalised forces Q.
template <int N, typename Lagrangian>
Vec<N> eulerLagrangeAcceleration(Lagrangian&& L, const Vec<N>& q, const Vec<N>& v, const Vec<N>& Q, double hq = 1e-4,
                                 double hv = 1e-2)
{
    Eigen::Matrix<double, N, N> H, B;
    Vec<N> dLdq;
    for (int i = 0; i < N; ++i) {
        const Vec<N> ei = Vec<N>::Unit(i);
        dLdq(i) = (L(q + hq * ei, v) - L(q - hq * ei, v)) / (2 * hq);
        for (int j = 0; j < N; ++j) {
            const Vec<N> ej = Vec<N>::Unit(j);
            H(i, j) = (L(q, v + hv * ei + hv * ej) - L(q, v + hv * ei - hv * ej) - L(q, v - hv * ei + hv * ej) +
                       L(q, v - hv * ei - hv * ej)) /
                      (4 * hv * hv);
            B(i, j) = (L(q + hq * ej, v + hv * ei) - L(q + hq * ej, v - hv * ei) - L(q - hq * ej, v + hv * ei) +
                       L(q - hq * ej, v - hv * ei)) /
                      (4 * hq * hv);
        }
    }
    return H.ldlt().solve(Q + dLdq - B * v);
}

/// ∫₀ˡ g(s) ds by 3-point Gauss–Legendre: exact for polynomials up to degree 5, so for the
/// kinetic (quadratic in s) and potential (linear in s) energy densities along a uniform rod.
template <typename F>
double alongRod(double length, F&& g)
{
    const double a = 0.7745966692414834;  // √(3/5)
    const double h = length / 2;
    return h * (5.0 / 9.0 * g(h * (1 - a)) + 8.0 / 9.0 * g(h) + 5.0 / 9.0 * g(h * (1 + a)));
}

}  // namespace hsmc::test
