// SPDX-License-Identifier: MIT
#pragma once
// The cart double inverted pendulum (SPEC §5.2): two uniform rods on a cart, force on the cart.
// Physical coordinates: cart position xc, absolute rod angles th1 (lower), th2 (upper) from the
// upward vertical, positive when the tips move towards +x.
// Controller coordinates (SPEC §5.2 — the only ones under which the paper's gains stabilise):
//   x1 = th2 − th1 (upper rod relative to the lower), x3 = th1 (lower, absolute), x5 = xc,
// with x2, x4, x6 their rates.
#include "plants/Plant.h"

namespace hsmc::core {

class CartDoublePendulum final : public Plant {
public:
    struct Parameters {
        double cartMass = 1.0;  ///< M, kg
        double m1 = 1.0;        ///< lower rod mass, kg
        double m2 = 1.0;        ///< upper rod mass, kg
        double l1 = 0.1;        ///< lower rod length, m
        double l2 = 0.1;        ///< upper rod length, m
        double g = 9.81;        ///< m/s²
    };
    /// Physical coordinates and rates.
    struct Physical {
        double th1 = 0, th2 = 0, xc = 0;
        double dth1 = 0, dth2 = 0, dxc = 0;
    };

    CartDoublePendulum() = default;
    explicit CartDoublePendulum(const Parameters& p);

    [[nodiscard]] std::string_view id() const override { return "cart-double-pendulum"; }
    [[nodiscard]] std::string_view displayName() const override { return "Cart double inverted pendulum"; }
    [[nodiscard]] int subsystems() const override { return 3; }
    [[nodiscard]] Dynamics dynamics(const State& x) const override;
    [[nodiscard]] std::array<double, kMaxSubsystems * kMaxSubsystems> massMatrix(const State& x) const override;
    /// u is a force on the cart, along x5.
    [[nodiscard]] SubVec inputDirection() const override { return {0.0, 0.0, 1.0}; }
    /// x1 = θ2 − θ1 is joint 2 (between the rods), x3 = θ1 joint 1 (cart to lower rod), x5 the cart.
    [[nodiscard]] std::string_view jointKey(int i) const override
    {
        return i == 0 ? "joint2" : i == 1 ? "joint1" : "cart";
    }
    /// Checked with a 50 ms pulse at t = 1 s of the paper's case: the cart or a rod moves visibly
    /// and both controllers bring it back.
    [[nodiscard]] double referenceKick(int i) const override { return i == 0 ? 0.02 : i == 1 ? 0.05 : 10.0; }
    [[nodiscard]] double energy(const State& x) const override;
    [[nodiscard]] SubVec slopeBounds() const override;
    [[nodiscard]] std::string_view slopeBoundsNote() const override
    {
        return "c3_0 uses the paper's printed formula; the derivation suggests /4 for its last /2 (13.08)";
    }
    [[nodiscard]] std::vector<PlantParameter> parameters() const override;
    [[nodiscard]] PlantPose pose(const State& x) const override;
    [[nodiscard]] double reach() const override { return p_.l1 + p_.l2; }
    [[nodiscard]] std::string stateName(int j) const override;
    [[nodiscard]] std::string stateUnit(int j) const override;
    [[nodiscard]] std::string_view inputUnit() const override { return "N"; }
    /// Lower rod at th1 = x3, upper rod at th2 = x1 + x3 (x1 is relative), cart at xc = x5.
    [[nodiscard]] std::span<const EnvelopeLimit> envelope() const override;
    [[nodiscard]] std::string_view inputName() const override { return "force on the cart"; }

    [[nodiscard]] const Parameters& params() const { return p_; }
    [[nodiscard]] static Physical toPhysical(const State& x);
    [[nodiscard]] static State fromPhysical(const Physical& q);

private:
    Parameters p_{};
};

}  // namespace hsmc::core
