// SPDX-License-Identifier: MIT
#include "plants/CartDoublePendulum.h"

#include <cmath>
#include <stdexcept>

namespace hsmc::core {

namespace {
// The lumped constants of SPEC §5.2.
struct Lumped {
    double A, B, C, D2, E, F;
};
Lumped lumped(const CartDoublePendulum::Parameters& p)
{
    return {p.cartMass + p.m1 + p.m2, p.m1 * p.l1 / 2.0 + p.m2 * p.l1, p.m1 * p.l1 * p.l1 / 3.0 + p.m2 * p.l1 * p.l1,
            p.m2 * p.l2 / 2.0,        p.m2 * p.l1 * p.l2 / 2.0,        p.m2 * p.l2 * p.l2 / 3.0};
}
}  // namespace

CartDoublePendulum::CartDoublePendulum(const Parameters& p) : p_(p) {}

CartDoublePendulum::Physical CartDoublePendulum::toPhysical(const State& x)
{
    return {x[2], x[0] + x[2], x[4], x[3], x[1] + x[3], x[5]};
}

State CartDoublePendulum::fromPhysical(const Physical& q)
{
    return {q.th2 - q.th1, q.dth2 - q.dth1, q.th1, q.dth1, q.xc, q.dxc};
}

Dynamics CartDoublePendulum::dynamics(const State& x) const
{
    const auto [A, B, C, D2, E, F] = lumped(p_);
    const double g = p_.g;
    const Physical q = toPhysical(x);
    const double s1 = std::sin(q.th1), c1 = std::cos(q.th1);
    const double s2 = std::sin(q.th2), c2 = std::cos(q.th2);
    const double s12 = s1 * c2 - c1 * s2;  // sin(th1 − th2)
    const double c12 = c1 * c2 + s1 * s2;  // cos(th1 − th2)

    // M q'' = r0 + [0, 0, 1] u with the symmetric mass matrix
    //   M = [a b c; b d e; c e f] = [C, E c12, B c1; E c12, F, D2 c2; B c1, D2 c2, A],
    // solved by its adjugate (closed form, no general 3×3 inverse): M⁻¹ = adj(M) / det M. M is SPD.
    const double a = C, b = E * c12, c = B * c1, dd = F, e = D2 * c2, f = A;
    const double a11 = dd * f - e * e, a12 = c * e - b * f, a13 = b * e - dd * c;
    const double a22 = a * f - c * c, a23 = b * c - a * e, a33 = a * dd - b * b;
    const double inv = 1.0 / (a * a11 + b * a12 + c * a13);
    const double r1 = -E * s12 * q.dth2 * q.dth2 + B * g * s1;
    const double r2 = E * s12 * q.dth1 * q.dth1 + D2 * g * s2;
    const double r3 = B * s1 * q.dth1 * q.dth1 + D2 * s2 * q.dth2 * q.dth2;
    // [th1'', th2'', xc''] with u = 0, and their change per unit force (M⁻¹'s last column).
    const double acc0[3] = {(a11 * r1 + a12 * r2 + a13 * r3) * inv, (a12 * r1 + a22 * r2 + a23 * r3) * inv,
                            (a13 * r1 + a23 * r2 + a33 * r3) * inv};
    const double accU[3] = {a13 * inv, a23 * inv, a33 * inv};

    // Controller coordinates: x1'' = th2'' − th1'', x3'' = th1'', x5'' = xc''.
    Dynamics d;
    d.f = {acc0[1] - acc0[0], acc0[0], acc0[2]};
    d.b = {accU[1] - accU[0], accU[0], accU[2]};
    return d;
}

std::array<double, kMaxSubsystems * kMaxSubsystems> CartDoublePendulum::massMatrix(const State& x) const
{
    // M in the physical coordinates q = (θ1, θ2, xc) (the one dynamics() solves with),
    //   M_q = [C, E c12, B c1; E c12, F, D2 c2; B c1, D2 c2, A],
    // carried to the controller's p = (x1, x3, x5) = (θ2 − θ1, θ1, xc) by q = T p, M_p = Tᵀ M_q T:
    // T's columns are e_θ2 (for x1), e_θ1 + e_θ2 (for x3) and e_xc (for x5), written out.
    const auto [A, B, C, D2, E, F] = lumped(p_);
    const Physical q = toPhysical(x);
    const double bc1 = B * std::cos(q.th1), dc2 = D2 * std::cos(q.th2), ec12 = E * std::cos(q.th1 - q.th2);
    const double m01 = ec12 + F, m12 = bc1 + dc2;
    return {F, m01, dc2, m01, C + 2.0 * ec12 + F, m12, dc2, m12, A};
}

double CartDoublePendulum::energy(const State& x) const
{
    const auto [A, B, C, D2, E, F] = lumped(p_);
    const Physical q = toPhysical(x);
    return 0.5 * A * q.dxc * q.dxc + B * std::cos(q.th1) * q.dxc * q.dth1 + D2 * std::cos(q.th2) * q.dxc * q.dth2 +
           0.5 * C * q.dth1 * q.dth1 + E * std::cos(q.th1 - q.th2) * q.dth1 * q.dth2 + 0.5 * F * q.dth2 * q.dth2 +
           B * p_.g * std::cos(q.th1) + D2 * p_.g * std::cos(q.th2);
}

SubVec CartDoublePendulum::slopeBounds() const
{
    // SPEC §4, the paper's printed closed forms (its C uses m2·l2²).
    const auto& [M, m1, m2, l1, l2, g] = p_;
    const double A = M + m1 + m2;
    const double B = m1 * l1 / 2.0 + m2 * l1;
    const double C = m1 * l1 * l1 / 3.0 + m2 * l2 * l2;
    const double den = (m2 / 4.0 - A / 3.0) * (B * B - A * C) - m2 * (B - A * l1) * (B - A * l1) / 4.0;
    return {g * std::abs(A * A * (B / 3.0 - m2 * l2 / 4.0) / den),
            g * std::abs(A * A * (C - B * l1) / (2.0 * l2 * den)),
            g * std::abs((A * B * (B / 3.0 - m2 * l1 / 4.0) + A * (C * m2 - B * m2 * l1) / 2.0) / den)};
}

std::vector<PlantParameter> CartDoublePendulum::parameters() const
{
    return {
        {"M", "M", "kg", "Mass of the cart", p_.cartMass},
        {"m1", "m1", "kg", "Mass of the lower rod (uniform)", p_.m1},
        {"m2", "m2", "kg", "Mass of the upper rod (uniform)", p_.m2},
        {"l1", "l1", "m", "Length of the lower rod", p_.l1},
        {"l2", "l2", "m", "Length of the upper rod", p_.l2},
        {"g", "g", "m/s²", "Gravitational acceleration", p_.g},
    };
}

std::span<const EnvelopeLimit> CartDoublePendulum::envelope() const
{
    static constexpr EnvelopeLimit kLimits[] = {
        {"lower rod", EnvelopeKind::Angle, {0.0, 0.0, 1.0, 0.0, 0.0, 0.0}},
        {"upper rod", EnvelopeKind::Angle, {1.0, 0.0, 1.0, 0.0, 0.0, 0.0}},
        {"cart", EnvelopeKind::Track, {0.0, 0.0, 0.0, 0.0, 1.0, 0.0}},
    };
    return kLimits;
}

PlantPose CartDoublePendulum::pose(const State& x) const
{
    const Physical q = toPhysical(x);
    PlantPose pose;
    pose.onCart = true;
    pose.chainSize = 3;
    pose.chain[0] = {q.xc, 0.0};
    pose.chain[1] = {q.xc + p_.l1 * std::sin(q.th1), p_.l1 * std::cos(q.th1)};
    pose.chain[2] = {pose.chain[1].x + p_.l2 * std::sin(q.th2), pose.chain[1].y + p_.l2 * std::cos(q.th2)};
    return pose;
}

std::string CartDoublePendulum::stateName(int j) const
{
    static const char* names[] = {"x1 = θ2 − θ1 (upper rod relative to lower)",
                                  "x2 = x1' (its rate)",
                                  "x3 = θ1 (lower rod from upright)",
                                  "x4 = θ1' (its rate)",
                                  "x5 = cart position",
                                  "x6 = cart velocity"};
    if (j < 0 || j >= states()) throw std::out_of_range("the cart double pendulum has 6 states");
    return names[j];
}

std::string CartDoublePendulum::stateUnit(int j) const
{
    static const char* units[] = {"rad", "rad/s", "rad", "rad/s", "m", "m/s"};
    if (j < 0 || j >= states()) throw std::out_of_range("the cart double pendulum has 6 states");
    return units[j];
}

}  // namespace hsmc::core
