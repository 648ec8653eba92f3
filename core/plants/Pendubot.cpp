// SPDX-License-Identifier: MIT
#include "plants/Pendubot.h"

#include "model/SinCos.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hsmc::core {

Pendubot::Pendubot(const Parameters& p) : p_(p) {}

Dynamics Pendubot::dynamics(const State& x) const
{
    const auto& [t1, t2, t3, t4, t5, g] = p_;
    // q1 = x1 + π/2, so sin q1 = cos x1 and cos q1 = −sin x1: two sin/cos pairs per call, through
    // core::sinCos, the one the batch kernel computes in its lanes (bit-identical runs).
    double sx1, cx1, s2, c2;
    sinCos(x[0], sx1, cx1);
    sinCos(x[2], s2, c2);
    const double sq1 = cx1;
    const double cq1 = -sx1;
    const double cq12 = cq1 * c2 - sq1 * s2;  // cos(q1 + q2)
    const double dq1 = x[1];
    const double dq2 = x[3];

    const double m11 = t1 + t2 + 2.0 * t3 * c2;
    const double m12 = t2 + t3 * c2;
    const double m22 = t2;
    const double det = m11 * m22 - m12 * m12;  // > 0: M is positive definite

    // M q'' = [u, 0] − h − G
    const double r1 = t3 * s2 * (2.0 * dq1 * dq2 + dq2 * dq2) - t4 * g * cq1 - t5 * g * cq12;
    const double r2 = -t3 * s2 * dq1 * dq1 - t5 * g * cq12;

    Dynamics d;
    d.f[0] = (m22 * r1 - m12 * r2) / det;
    d.f[1] = (-m12 * r1 + m11 * r2) / det;
    d.b[0] = m22 / det;
    d.b[1] = -m12 / det;
    return d;
}

std::array<double, kMaxSubsystems * kMaxSubsystems> Pendubot::massMatrix(const State& x) const
{
    // The controller's positions are q1 − π/2 and q2: M in them is M in (q1, q2).
    // cos through core::sinCos like dynamics: a kick pulse on a run must act alike on both paths.
    const auto& [t1, t2, t3, t4, t5, g] = p_;
    double s2, c2;
    sinCos(x[2], s2, c2);
    const double m12 = t2 + t3 * c2;
    return {t1 + t2 + 2.0 * t3 * c2, m12, m12, t2, 0.0, 0.0, 0.0, 0.0, 0.0};
}

double Pendubot::energy(const State& x) const
{
    const auto& [t1, t2, t3, t4, t5, g] = p_;
    const double q1 = x[0] + std::numbers::pi / 2.0;
    const double q2 = x[2];
    const double c2 = std::cos(q2);
    const double m11 = t1 + t2 + 2.0 * t3 * c2;
    const double m12 = t2 + t3 * c2;
    const double m22 = t2;
    const double dq1 = x[1];
    const double dq2 = x[3];
    const double kinetic = 0.5 * (m11 * dq1 * dq1 + 2.0 * m12 * dq1 * dq2 + m22 * dq2 * dq2);
    return kinetic + t4 * g * std::sin(q1) + t5 * g * std::sin(q1 + q2);
}

SubVec Pendubot::slopeBounds() const
{
    const auto& [t1, t2, t3, t4, t5, g] = p_;
    const double den = t1 * t2 - t3 * t3;
    return {g * std::abs((t3 * t5 - t2 * t4) / den), g * std::abs((t5 * (t1 + t3) - t4 * (t2 + t3)) / den), 0.0};
}

std::vector<PlantParameter> Pendubot::parameters() const
{
    return {
        {"theta1", "θ1", "kg·m²", "Lumped inertia θ1 = m1·lc1² + m2·l1² + I1", p_.theta1},
        {"theta2", "θ2", "kg·m²", "Lumped inertia θ2 = m2·lc2² + I2", p_.theta2},
        {"theta3", "θ3", "kg·m²", "Coupling inertia θ3 = m2·l1·lc2", p_.theta3},
        {"theta4", "θ4", "kg·m", "Gravity moment of the first link θ4 = m1·lc1 + m2·l1", p_.theta4},
        {"theta5", "θ5", "kg·m", "Gravity moment of the second link θ5 = m2·lc2", p_.theta5},
        {"g", "g", "m/s²", "Gravitational acceleration", p_.g},
    };
}

std::span<const EnvelopeLimit> Pendubot::envelope() const
{
    static constexpr EnvelopeLimit kLimits[] = {
        {"link 1", EnvelopeKind::Angle, {1.0, 0.0, 0.0, 0.0, 0.0, 0.0}},
        {"link 2", EnvelopeKind::Angle, {1.0, 0.0, 1.0, 0.0, 0.0, 0.0}},
    };
    return kLimits;
}

PlantPose Pendubot::pose(const State& x) const
{
    const double q1 = x[0] + std::numbers::pi / 2.0;
    const double q12 = q1 + x[2];
    PlantPose pose;
    pose.chainSize = 3;
    pose.chain[0] = {0.0, 0.0};
    pose.chain[1] = {link1() * std::cos(q1), link1() * std::sin(q1)};
    pose.chain[2] = {pose.chain[1].x + link2() * std::cos(q12), pose.chain[1].y + link2() * std::sin(q12)};
    return pose;
}

std::string Pendubot::stateName(int j) const
{
    static const char* names[] = {"x1 = q1 − π/2 (link 1 from upright)", "x2 = q1' (link 1 rate)",
                                  "x3 = q2 (link 2 relative to link 1)", "x4 = q2' (link 2 rate)"};
    if (j < 0 || j >= states()) throw std::out_of_range("Pendubot has 4 states");
    return names[j];
}

std::string Pendubot::stateUnit(int j) const
{
    if (j < 0 || j >= states()) throw std::out_of_range("Pendubot has 4 states");
    return j % 2 == 0 ? "rad" : "rad/s";
}

}  // namespace hsmc::core
