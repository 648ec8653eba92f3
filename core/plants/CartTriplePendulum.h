// SPDX-License-Identifier: MIT
#pragma once
// The cart triple inverted pendulum: three uniform rods in a chain on a cart, force on the cart
// (help: cart-triple-pendulum.md). The paper's cart double pendulum with a third rod on top; the
// lab's own plant, not one the paper treats.
// Physical coordinates: cart position xc, absolute rod angles th1 (lower), th2 (middle), th3
// (upper) from the upward vertical, positive when the tips move towards +x.
// Controller coordinates, the cart double pendulum's convention carried to three rods (relative
// angles from the top down, the lower rod absolute, the cart last):
//   x1 = th3 − th2 (upper rod relative to the middle), x3 = th2 − th1 (middle relative to the
//   lower), x5 = th1 (lower, absolute), x7 = xc,
// with x2, x4, x6, x8 their rates. Subsystems: upper, middle, lower rod, cart.
#include "plants/Plant.h"

namespace hsmc::core {

class CartTriplePendulum final : public Plant {
public:
    /// Nominal values: the paper's cart double pendulum (M = 1 kg, rods of 1 kg and 0.1 m) with a
    /// third rod like the other two.
    struct Parameters {
        double cartMass = 1.0;  ///< M, kg
        double m1 = 1.0;        ///< lower rod mass, kg
        double m2 = 1.0;        ///< middle rod mass, kg
        double m3 = 1.0;        ///< upper rod mass, kg
        double l1 = 0.1;        ///< lower rod length, m
        double l2 = 0.1;        ///< middle rod length, m
        double l3 = 0.1;        ///< upper rod length, m
        double g = 9.81;        ///< m/s²
    };
    /// Physical coordinates and rates: th[0..2] the rods from the lower up, xc the cart.
    struct Physical {
        std::array<double, 3> th{}, dth{};
        double xc = 0.0, dxc = 0.0;
    };

    CartTriplePendulum() = default;
    explicit CartTriplePendulum(const Parameters& p);

    [[nodiscard]] std::string_view id() const override { return "cart-triple-pendulum"; }
    [[nodiscard]] std::string_view displayName() const override { return "Cart triple inverted pendulum"; }
    [[nodiscard]] int subsystems() const override { return 4; }
    [[nodiscard]] Dynamics dynamics(const State& x) const override;
    [[nodiscard]] std::array<double, kMaxSubsystems * kMaxSubsystems> massMatrix(const State& x) const override;
    /// u is a force on the cart, along x7.
    [[nodiscard]] SubVec inputDirection() const override { return {0.0, 0.0, 0.0, 1.0}; }
    /// x1 is joint 3 (middle to upper rod), x3 joint 2, x5 joint 1 (cart to lower rod), x7 the cart.
    [[nodiscard]] std::string_view jointKey(int i) const override
    {
        return i == 0 ? "joint3" : i == 1 ? "joint2" : i == 2 ? "joint1" : "cart";
    }
    [[nodiscard]] double energy(const State& x) const override;
    /// The rule the lab applies to every plant (help: cart-triple-pendulum.md): tilt the whole
    /// chain rigidly by a small θ (every rod at θ, at rest); c_i0 = |f_i / θ| as θ → 0 for the
    /// physical coordinates in the order lower, middle, upper rod, cart.
    [[nodiscard]] SubVec slopeBounds() const override;
    [[nodiscard]] std::vector<PlantParameter> parameters() const override;
    [[nodiscard]] PlantPose pose(const State& x) const override;
    [[nodiscard]] double reach() const override { return p_.l1 + p_.l2 + p_.l3; }
    [[nodiscard]] std::string stateName(int j) const override;
    [[nodiscard]] std::string stateUnit(int j) const override;
    [[nodiscard]] std::string_view inputUnit() const override { return "N"; }
    /// Lower rod at th1 = x5, middle at th2 = x3 + x5, upper at th3 = x1 + x3 + x5, cart at x7.
    [[nodiscard]] std::span<const EnvelopeLimit> envelope() const override;
    [[nodiscard]] std::string_view inputName() const override { return "force on the cart"; }

    [[nodiscard]] const Parameters& params() const { return p_; }
    [[nodiscard]] static Physical toPhysical(const State& x);
    [[nodiscard]] static State fromPhysical(const Physical& q);

private:
    Parameters p_{};
};

}  // namespace hsmc::core
