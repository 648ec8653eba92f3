// SPDX-License-Identifier: MIT
#include "plants/CartPole.h"

#include <cmath>
#include <stdexcept>

namespace hsmc::core {

CartPole::CartPole(const Parameters& p) : p_(p) {}

Dynamics CartPole::dynamics(const State& x) const
{
    const auto& [M, m, l, g] = p_;
    const double s = std::sin(x[0]), c = std::cos(x[0]);
    // The 2×2 mass matrix [J, K c; K c, A] in (th, xc), solved by its adjugate.
    const double J = 4.0 / 3.0 * m * l * l, K = m * l, A = M + m;
    const double inv = 1.0 / (J * A - K * K * c * c);  // > 0: J A − K² = m l² (M + m/3)
    const double r1 = K * g * s;                       // gravity on the pole
    const double r2 = K * s * x[1] * x[1];             // the pole's centrifugal pull on the cart (u apart)
    Dynamics d;
    d.f = {(A * r1 - K * c * r2) * inv, (J * r2 - K * c * r1) * inv};
    d.b = {-K * c * inv, J * inv};
    return d;
}

std::array<double, kMaxSubsystems * kMaxSubsystems> CartPole::massMatrix(const State& x) const
{
    const auto& [M, m, l, g] = p_;
    const double kc = m * l * std::cos(x[0]);
    std::array<double, kMaxSubsystems * kMaxSubsystems> mm{};
    // Row-major n×n = 2×2 in the first four entries (x1 = th, x3 = xc).
    mm[0] = 4.0 / 3.0 * m * l * l;
    mm[1] = kc;
    mm[2] = kc;
    mm[3] = M + m;
    return mm;
}

double CartPole::energy(const State& x) const
{
    const auto& [M, m, l, g] = p_;
    const double c = std::cos(x[0]);
    return 0.5 * (M + m) * x[3] * x[3] + m * l * c * x[3] * x[1] + 0.5 * (4.0 / 3.0) * m * l * l * x[1] * x[1] +
           m * g * l * c;
}

SubVec CartPole::slopeBounds() const
{
    // The paper's rule (eq. 4), c_i0 = |lim f_i / x1| as the pole's angle x1 → 0 with the other
    // states at rest, i.e. |∂f_i/∂x1| at the upright — the reading under which the paper's own
    // Pendubot bounds (66.97, 68.68) come out of its model. With Δ = l (4/3 (M + m) − m):
    //   c10 = g (M + m) / Δ (the pole's own instability), c20 = m g l / Δ (the cart's pull).
    const auto& [M, m, l, g] = p_;
    const double delta = l * (4.0 / 3.0 * (M + m) - m);
    return {g * (M + m) / delta, m * g * l / delta};
}

std::vector<PlantParameter> CartPole::parameters() const
{
    return {
        {"M", "M", "kg", "Mass of the cart", p_.cartMass},
        {"m", "m", "kg", "Mass of the pole (uniform)", p_.m},
        {"l", "l", "m", "Half the pole's length: pivot to its centre of mass", p_.l},
        {"g", "g", "m/s²", "Gravitational acceleration", p_.g},
    };
}

std::span<const EnvelopeLimit> CartPole::envelope() const
{
    static constexpr EnvelopeLimit kLimits[] = {
        {"pole", EnvelopeKind::Angle, {1.0, 0.0, 0.0, 0.0}},
        {"cart", EnvelopeKind::Track, {0.0, 0.0, 1.0, 0.0}},
    };
    return kLimits;
}

PlantPose CartPole::pose(const State& x) const
{
    PlantPose pose;
    pose.onCart = true;
    pose.chainSize = 2;
    pose.chain[0] = {x[2], 0.0};
    pose.chain[1] = {x[2] + 2.0 * p_.l * std::sin(x[0]), 2.0 * p_.l * std::cos(x[0])};
    return pose;
}

std::string CartPole::stateName(int j) const
{
    static const char* names[] = {"x1 = θ (pole from upright)", "x2 = θ' (its rate)", "x3 = cart position",
                                  "x4 = cart velocity"};
    if (j < 0 || j >= states()) throw std::out_of_range("the cart-pole has 4 states");
    return names[j];
}

std::string CartPole::stateUnit(int j) const
{
    static const char* units[] = {"rad", "rad/s", "m", "m/s"};
    if (j < 0 || j >= states()) throw std::out_of_range("the cart-pole has 4 states");
    return units[j];
}

}  // namespace hsmc::core
