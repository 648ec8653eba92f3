// SPDX-License-Identifier: MIT
#pragma once
// The rotary inverted (Furuta) pendulum: an arm turned in the horizontal plane by a motor about
// the vertical axis, and a pendulum hinged at the arm's tip, free to swing in the plane across
// the arm (n = 2; K. Furuta, M. Yamakita, S. Kobayashi (1992), "Swing-up control of inverted
// pendulum using pseudo-state feedback", Proc. IMechE I 206; the equations as in B. S. Cazzolato,
// Z. Prime (2011), "On the dynamics of the Furuta pendulum", J. Control Sci. Eng. 2011:528341,
// with both links uniform slender rods, frictionless).
// Nominal values: the Quanser QUBE-Servo 2 rotary pendulum module (user manual / datasheet):
// arm m1 = 0.095 kg, L1 = 0.085 m; pendulum m2 = 0.024 kg, L2 = 0.129 m; g = 9.81 m/s². Input:
// the motor's torque on the arm, N·m.
// Physical coordinates: the arm angle th about the vertical axis (positive counter-clockwise
// seen from above) and the pendulum angle al from the upward vertical, positive when the tip
// moves the way th increases. With Jp = m2 L2²/3, Jr = m1 L1²/3 + m2 L1², K = m2 L1 L2/2 and
// G = m2 g L2/2:
//   T = ½ (Jr + Jp sin² al) th'² + K cos al th' al' + ½ Jp al'²,   V = G cos al,
//   [Jp, K cos al; K cos al, Jr + Jp sin² al] [al'', th''] =
//       [Jp sin al cos al th'² + G sin al, τ − 2 Jp sin al cos al al' th' + K sin al al'²].
// Controller coordinates, the pendulum first (the paper's order: unactuated angle, then the
// actuated one): x1 = al, x3 = th, with x2, x4 their rates. b(0) = (−K, Jp)/(Jp Jr − K²).
#include "plants/Plant.h"

namespace hsmc::core {

class FurutaPendulum final : public Plant {
public:
    struct Parameters {
        double m1 = 0.095;  ///< arm mass, kg
        double L1 = 0.085;  ///< arm length, pivot to the pendulum's hinge, m
        double m2 = 0.024;  ///< pendulum mass, kg
        double L2 = 0.129;  ///< pendulum length, m
        double g = 9.81;    ///< m/s²
    };

    FurutaPendulum() = default;
    explicit FurutaPendulum(const Parameters& p);

    [[nodiscard]] std::string_view id() const override { return "furuta-pendulum"; }
    [[nodiscard]] std::string_view displayName() const override { return "Rotary (Furuta) pendulum"; }
    [[nodiscard]] int subsystems() const override { return 2; }
    [[nodiscard]] Dynamics dynamics(const State& x) const override;
    [[nodiscard]] std::array<double, kMaxSubsystems * kMaxSubsystems> massMatrix(const State& x) const override;
    /// u is the motor's torque on the arm, along x3.
    [[nodiscard]] SubVec inputDirection() const override { return {0.0, 1.0}; }
    /// x1 is the pendulum's hinge at the arm tip (joint 2), x3 the motor's axis (joint 1).
    [[nodiscard]] std::string_view jointKey(int i) const override { return i == 0 ? "joint2" : "joint1"; }
    /// The arm's kick is declared, not the rule's M_ii·10/s² (0.004 N·m): the lab's actuator-limit
    /// slider reaches 10 kicks, and the default case already peaks at 0.095 N·m. 0.02 N·m for 50 ms
    /// turns the arm at about 2.5 rad/s: a visible push the controllers catch. The pendulum's
    /// kick keeps the rule.
    [[nodiscard]] double referenceKick(int i) const override { return i == 1 ? 0.02 : Plant::referenceKick(i); }
    [[nodiscard]] double energy(const State& x) const override;
    [[nodiscard]] SubVec slopeBounds() const override;
    [[nodiscard]] std::vector<PlantParameter> parameters() const override;
    /// Spatial: chain3 is motor axis → arm tip → pendulum tip, z up; chain is its side view (x, z).
    [[nodiscard]] PlantPose pose(const State& x) const override;
    [[nodiscard]] double reach() const override { return p_.L1 + p_.L2; }
    [[nodiscard]] std::string stateName(int j) const override;
    [[nodiscard]] std::string stateUnit(int j) const override;
    [[nodiscard]] std::string_view inputUnit() const override { return "N·m"; }
    /// The pendulum at al = x1. The arm turns freely about its vertical axis (it is not held
    /// upright and has no track), so it has no limit.
    [[nodiscard]] std::span<const EnvelopeLimit> envelope() const override;
    [[nodiscard]] std::string_view inputName() const override { return "torque on the arm"; }

    [[nodiscard]] const Parameters& params() const { return p_; }

private:
    Parameters p_{};
};

}  // namespace hsmc::core
