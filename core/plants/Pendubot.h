// SPDX-License-Identifier: MIT
#pragma once
// The Pendubot (SPEC §5.1): two links, torque on joint 1 only.
// q1: link 1 from the horizontal; q2: link 2 relative to link 1.
// Controller state x = [q1 − π/2, q1', q2, q2']; upright is x = 0.
#include "plants/Plant.h"

namespace hsmc::core {

class Pendubot final : public Plant {
public:
    /// Lumped parameters θ1..θ5 (kg·m², θ4 and θ5 in kg·m) and gravity g (m/s²).
    struct Parameters {
        double theta1 = 0.0308;
        double theta2 = 0.0106;
        double theta3 = 0.0095;
        double theta4 = 0.2086;
        double theta5 = 0.0630;
        double g = 9.81;
    };

    Pendubot() = default;
    explicit Pendubot(const Parameters& p);

    [[nodiscard]] std::string_view id() const override { return "pendubot"; }
    [[nodiscard]] std::string_view displayName() const override { return "Pendubot"; }
    [[nodiscard]] int subsystems() const override { return 2; }
    [[nodiscard]] Dynamics dynamics(const State& x) const override;
    [[nodiscard]] std::array<double, kMaxSubsystems * kMaxSubsystems> massMatrix(const State& x) const override;
    /// u is a torque on joint 1, along x1.
    [[nodiscard]] SubVec inputDirection() const override { return {1.0, 0.0, 0.0}; }
    [[nodiscard]] std::string_view jointKey(int i) const override { return i == 0 ? "joint1" : "joint2"; }
    /// Checked with a 50 ms pulse at t = 1 s of the paper's case: a link moves by 0.05 … 0.2 rad
    /// and both controllers bring it back.
    [[nodiscard]] double referenceKick(int i) const override { return i == 0 ? 2.0 : 0.1; }
    [[nodiscard]] double energy(const State& x) const override;
    [[nodiscard]] SubVec slopeBounds() const override;
    [[nodiscard]] std::vector<PlantParameter> parameters() const override;
    [[nodiscard]] PlantPose pose(const State& x) const override;
    [[nodiscard]] double reach() const override { return link1() + link2(); }
    [[nodiscard]] std::string stateName(int j) const override;
    [[nodiscard]] std::string stateUnit(int j) const override;
    [[nodiscard]] std::string_view inputUnit() const override { return "N·m"; }
    /// Link 1 at x1 = q1 − π/2 from upright; link 2 at x1 + x3 = q1 + q2 − π/2 (x3 = q2 is relative).
    [[nodiscard]] std::span<const EnvelopeLimit> envelope() const override;
    [[nodiscard]] std::string_view inputName() const override { return "torque on joint 1"; }

    [[nodiscard]] const Parameters& params() const { return p_; }
    /// Drawing lengths (m). θ3/θ5 = l1 exactly; l2 = 1.5 θ2/θ5 assumes a uniform link 2.
    [[nodiscard]] double link1() const { return p_.theta3 / p_.theta5; }
    [[nodiscard]] double link2() const { return 1.5 * p_.theta2 / p_.theta5; }

private:
    Parameters p_{};
};

}  // namespace hsmc::core
