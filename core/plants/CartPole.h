// SPDX-License-Identifier: MIT
#pragma once
// The cart-pole: one uniform pole hinged on a cart, a force on the cart (n = 2).
// Nominal values: Barto, Sutton & Anderson (1983), "Neuronlike adaptive elements that can solve
// difficult learning control problems", IEEE Trans. SMC 13(5) — cart M = 1 kg, pole m = 0.1 kg,
// half-length l = 0.5 m, g = 9.8 m/s² — with the frictionless equations as corrected by
// R. V. Florian (2007), "Correct equations for the dynamics of the cart-pole system".
// Physical coordinates: the cart position xc and the pole angle th from the upward vertical,
// positive when the tip moves towards +x (the cart double pendulum's convention).
// Lagrangian (pole inertia about its centre m(2l)²/12 = m l²/3):
//   T = ½ (M + m) xc'² + m l cos th xc' th' + ½ (4/3) m l² th'²,   V = m g l cos th,
//   [4/3 m l², m l cos th; m l cos th, M + m] [th'', xc''] = [m g l sin th, u + m l sin th th'²].
// Controller coordinates, pendulum first as the paper orders its subsystems (the unactuated
// angle, then the actuated cart): x1 = th, x3 = xc, with x2, x4 their rates. b(0) = (−1.4634,
// 0.9756) for the nominal values: the force tips the pole backwards, so λ1 must stay below
// b2/|b1| = 2/3 (there Σ α_i b_i(0) = λ1 b1 + b2 is zero).
#include "plants/Plant.h"

namespace hsmc::core {

class CartPole final : public Plant {
public:
    struct Parameters {
        double cartMass = 1.0;  ///< M, kg
        double m = 0.1;         ///< pole mass, kg
        double l = 0.5;         ///< half the pole's length (pivot to its centre), m
        double g = 9.8;         ///< m/s² (the value of Barto et al. and Florian)
    };

    CartPole() = default;
    explicit CartPole(const Parameters& p);

    [[nodiscard]] std::string_view id() const override { return "cart-pole"; }
    [[nodiscard]] std::string_view displayName() const override { return "Cart-pole"; }
    [[nodiscard]] int subsystems() const override { return 2; }
    [[nodiscard]] Dynamics dynamics(const State& x) const override;
    [[nodiscard]] std::array<double, kMaxSubsystems * kMaxSubsystems> massMatrix(const State& x) const override;
    /// u is a force on the cart, along x3.
    [[nodiscard]] SubVec inputDirection() const override { return {0.0, 1.0}; }
    /// x1 is the pole's hinge on the cart, x3 the cart.
    [[nodiscard]] std::string_view jointKey(int i) const override { return i == 0 ? "joint1" : "cart"; }
    [[nodiscard]] double energy(const State& x) const override;
    [[nodiscard]] SubVec slopeBounds() const override;
    [[nodiscard]] std::vector<PlantParameter> parameters() const override;
    [[nodiscard]] PlantPose pose(const State& x) const override;
    [[nodiscard]] double reach() const override { return 2.0 * p_.l; }
    [[nodiscard]] std::string stateName(int j) const override;
    [[nodiscard]] std::string stateUnit(int j) const override;
    [[nodiscard]] std::string_view inputUnit() const override { return "N"; }
    /// The pole at th = x1, the cart at xc = x3.
    [[nodiscard]] std::span<const EnvelopeLimit> envelope() const override;
    [[nodiscard]] std::string_view inputName() const override { return "force on the cart"; }

    [[nodiscard]] const Parameters& params() const { return p_; }

private:
    Parameters p_{};
};

}  // namespace hsmc::core
