// SPDX-License-Identifier: MIT
#include "plants/FurutaPendulum.h"

#include <cmath>
#include <stdexcept>

namespace hsmc::core {

namespace {
// The lumped inertias of the header comment.
struct Lumped {
    double Jp, Jr, K, G;
};
Lumped lumped(const FurutaPendulum::Parameters& p)
{
    return {p.m2 * p.L2 * p.L2 / 3.0, p.m1 * p.L1 * p.L1 / 3.0 + p.m2 * p.L1 * p.L1, p.m2 * p.L1 * p.L2 / 2.0,
            p.m2 * p.g * p.L2 / 2.0};
}
}  // namespace

FurutaPendulum::FurutaPendulum(const Parameters& p) : p_(p) {}

Dynamics FurutaPendulum::dynamics(const State& x) const
{
    const auto [Jp, Jr, K, G] = lumped(p_);
    const double s = std::sin(x[0]), c = std::cos(x[0]);
    const double al1 = x[1], th1 = x[3];
    // [a, b; b, d] [al'', th''] = [r1, r2 + τ], solved by its adjugate; the determinant
    // Jp (Jr + Jp s²) − K² c² ≥ Jp Jr − K² = m2 L1² L2² (m1/9 + m2/12) > 0.
    const double a = Jp, b = K * c, d = Jr + Jp * s * s;
    const double inv = 1.0 / (a * d - b * b);
    const double r1 = Jp * s * c * th1 * th1 + G * s;
    const double r2 = -2.0 * Jp * s * c * al1 * th1 + K * s * al1 * al1;
    Dynamics out;
    out.f = {(d * r1 - b * r2) * inv, (a * r2 - b * r1) * inv};
    out.b = {-b * inv, a * inv};
    return out;
}

std::array<double, kMaxSubsystems * kMaxSubsystems> FurutaPendulum::massMatrix(const State& x) const
{
    const auto [Jp, Jr, K, G] = lumped(p_);
    const double s = std::sin(x[0]);
    const double kc = K * std::cos(x[0]);
    std::array<double, kMaxSubsystems * kMaxSubsystems> mm{};
    // Row-major 2×2 in (x1, x3) = (al, th).
    mm[0] = Jp;
    mm[1] = kc;
    mm[2] = kc;
    mm[3] = Jr + Jp * s * s;
    return mm;
}

double FurutaPendulum::energy(const State& x) const
{
    const auto [Jp, Jr, K, G] = lumped(p_);
    const double s = std::sin(x[0]), c = std::cos(x[0]);
    return 0.5 * (Jr + Jp * s * s) * x[3] * x[3] + K * c * x[3] * x[1] + 0.5 * Jp * x[1] * x[1] + G * c;
}

SubVec FurutaPendulum::slopeBounds() const
{
    // The paper's rule (eq. 4), c_i0 = |lim f_i / x1| as the pendulum's angle x1 → 0 with the
    // other states at rest, i.e. |∂f_i/∂x1| at the upright (the reading under which the paper's
    // Pendubot bounds come out of its model): with Δ = Jp Jr − K²,
    //   c10 = Jr G / Δ (the pendulum's own instability), c20 = K G / Δ (its pull on the arm).
    const auto [Jp, Jr, K, G] = lumped(p_);
    const double delta = Jp * Jr - K * K;
    return {Jr * G / delta, K * G / delta};
}

std::vector<PlantParameter> FurutaPendulum::parameters() const
{
    return {
        {"m1", "m1", "kg", "Mass of the arm (uniform)", p_.m1},
        {"L1", "L1", "m", "Length of the arm: motor axis to the pendulum's hinge", p_.L1},
        {"m2", "m2", "kg", "Mass of the pendulum (uniform)", p_.m2},
        {"L2", "L2", "m", "Length of the pendulum", p_.L2},
        {"g", "g", "m/s²", "Gravitational acceleration", p_.g},
    };
}

std::span<const EnvelopeLimit> FurutaPendulum::envelope() const
{
    static constexpr EnvelopeLimit kLimits[] = {
        {"pendulum", EnvelopeKind::Angle, {1.0, 0.0, 0.0, 0.0}},
    };
    return kLimits;
}

PlantPose FurutaPendulum::pose(const State& x) const
{
    const double sa = std::sin(x[0]), ca = std::cos(x[0]);
    const double st = std::sin(x[2]), ct = std::cos(x[2]);
    PlantPose pose;
    pose.spatial = true;
    pose.chainSize = 3;
    // The arm along e_r = (cos th, sin th, 0); the pendulum in the plane of e_t = (−sin th,
    // cos th, 0) and the vertical, leaning towards +e_t when al > 0.
    pose.chain3[0] = {0.0, 0.0, 0.0};
    pose.chain3[1] = {p_.L1 * ct, p_.L1 * st, 0.0};
    pose.chain3[2] = {pose.chain3[1].x - p_.L2 * sa * st, pose.chain3[1].y + p_.L2 * sa * ct, p_.L2 * ca};
    // The side view looks at the motor from beyond the arm's tip at rest (from +x towards the
    // axis; y to the right, z up): the plane the pendulum swings in when th = 0, so a lean of the
    // pendulum shows as a lean, and the arm's turn foreshortens (the top view shows it whole).
    for (int k = 0; k < pose.chainSize; ++k) pose.chain[k] = {pose.chain3[k].y, pose.chain3[k].z};
    return pose;
}

std::string FurutaPendulum::stateName(int j) const
{
    static const char* names[] = {"x1 = α (pendulum from upright)", "x2 = α' (its rate)", "x3 = θ (arm angle)",
                                  "x4 = θ' (its rate)"};
    if (j < 0 || j >= states()) throw std::out_of_range("the rotary pendulum has 4 states");
    return names[j];
}

std::string FurutaPendulum::stateUnit(int j) const
{
    static const char* units[] = {"rad", "rad/s", "rad", "rad/s"};
    if (j < 0 || j >= states()) throw std::out_of_range("the rotary pendulum has 4 states");
    return units[j];
}

}  // namespace hsmc::core
