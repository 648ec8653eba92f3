// SPDX-License-Identifier: MIT
#pragma once
// A plant for the view tests that is only a drawing: a rotary (Furuta) pendulum in space — an
// arm of length r turning about the vertical by angle x3, a pendulum of length L at its end tilted
// by x1 from upright in the plane perpendicular to the arm — or a planar chain of three rods on a
// cart (cart at x3, every rod tilted by x1). Its dynamics are not used by a view; the geometry is
// written out here so a test can compare the drawing with numbers worked by hand.
#include "plants/Plant.h"

#include <cmath>

namespace hsmc::test {

class TestChainPlant final : public core::Plant {
public:
    enum class Shape { Rotary, CartThreeRods };
    explicit TestChainPlant(Shape shape) : shape_(shape) {}

    static constexpr double kArm = 0.2, kPendulum = 0.3, kRod = 0.15;

    [[nodiscard]] std::string_view id() const override { return "test-chain"; }
    [[nodiscard]] std::string_view displayName() const override { return "Test chain"; }
    [[nodiscard]] int subsystems() const override { return 2; }
    [[nodiscard]] core::Dynamics dynamics(const core::State&) const override { return {}; }
    [[nodiscard]] std::array<double, core::kMaxSubsystems * core::kMaxSubsystems> massMatrix(
        const core::State&) const override
    {
        std::array<double, core::kMaxSubsystems * core::kMaxSubsystems> m{};
        m[0] = 0.01;
        m[3] = 0.02;
        return m;
    }
    [[nodiscard]] core::SubVec inputDirection() const override { return {0.0, 1.0}; }
    [[nodiscard]] std::string_view jointKey(int i) const override { return i == 0 ? "joint2" : "joint1"; }
    [[nodiscard]] double energy(const core::State&) const override { return 0.0; }
    [[nodiscard]] core::SubVec slopeBounds() const override { return {10.0, 10.0}; }
    [[nodiscard]] std::vector<core::PlantParameter> parameters() const override { return {}; }
    [[nodiscard]] double reach() const override { return shape_ == Shape::Rotary ? kArm + kPendulum : 3 * kRod; }
    [[nodiscard]] std::string stateName(int j) const override { return "x" + std::to_string(j + 1); }
    [[nodiscard]] std::string stateUnit(int j) const override
    {
        return shape_ == Shape::CartThreeRods && j >= 2 ? (j == 2 ? "m" : "m/s") : (j % 2 ? "rad/s" : "rad");
    }
    [[nodiscard]] std::string_view inputUnit() const override { return shape_ == Shape::Rotary ? "N·m" : "N"; }
    [[nodiscard]] std::span<const core::EnvelopeLimit> envelope() const override { return {}; }
    [[nodiscard]] std::string_view inputName() const override { return "test input"; }

    [[nodiscard]] core::PlantPose pose(const core::State& x) const override
    {
        core::PlantPose p;
        if (shape_ == Shape::CartThreeRods) {
            p.onCart = true;
            p.chainSize = 4;
            p.chain[0] = {x[2], 0.0};
            for (int i = 1; i < 4; ++i)
                p.chain[i] = {p.chain[i - 1].x + kRod * std::sin(x[0]), p.chain[i - 1].y + kRod * std::cos(x[0])};
            return p;
        }
        const double th = x[2], al = x[0];
        p.spatial = true;
        p.chainSize = 3;
        p.chain3[0] = {0.0, 0.0, 0.0};
        p.chain3[1] = {kArm * std::cos(th), kArm * std::sin(th), 0.0};
        p.chain3[2] = {p.chain3[1].x - kPendulum * std::sin(al) * std::sin(th),
                       p.chain3[1].y + kPendulum * std::sin(al) * std::cos(th), kPendulum * std::cos(al)};
        for (int i = 0; i < 3; ++i) p.chain[i] = {p.chain3[i].x, p.chain3[i].z};
        return p;
    }

private:
    Shape shape_;
};

}  // namespace hsmc::test
