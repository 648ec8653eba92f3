// SPDX-License-Identifier: MIT
#include "plants/CartTriplePendulum.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <stdexcept>

namespace hsmc::core {

namespace {
using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

// The chain's constants, from the Lagrangian of uniform rods (centre of mass at mid-length,
// inertia m l²/12 about it) with absolute angles:
//   h_j = m_j l_j / 2 + l_j Σ_{i>j} m_i   (first moment of rod j and all it carries about joint j),
//   I_j = m_j l_j² / 3 + l_j² Σ_{i>j} m_i (inertia of rod j and the masses above it, about joint j),
//   a_jk = l_j h_k for j < k              (coupling of rods j and k),
// so that M(q) has M_xx = M + Σ m, M_x,j = h_j cos th_j, M_jj = I_j, M_jk = a_jk cos(th_j − th_k),
// and the potential energy is g Σ h_j cos th_j. With the third rod's mass 0 these are the cart
// double pendulum's B, C, D2, E, F.
struct Chain {
    double total;  // M + m1 + m2 + m3
    std::array<double, 3> h, inertia;
    std::array<std::array<double, 3>, 3> a;  // symmetric, a[j][j] = inertia[j]
};

Chain chain(const CartTriplePendulum::Parameters& p)
{
    const std::array<double, 3> m{p.m1, p.m2, p.m3}, l{p.l1, p.l2, p.l3};
    Chain c{};
    c.total = p.cartMass + p.m1 + p.m2 + p.m3;
    for (int j = 0; j < 3; ++j) {
        double above = 0.0;
        for (int i = j + 1; i < 3; ++i) above += m[i];
        c.h[j] = m[j] * l[j] / 2.0 + l[j] * above;
        c.inertia[j] = m[j] * l[j] * l[j] / 3.0 + l[j] * l[j] * above;
    }
    for (int j = 0; j < 3; ++j) {
        c.a[j][j] = c.inertia[j];
        for (int k = j + 1; k < 3; ++k) c.a[j][k] = c.a[k][j] = l[j] * c.h[k];
    }
    return c;
}

// M(q) in the physical coordinates (th1, th2, th3, xc).
Matrix4 physicalMass(const Chain& c, const CartTriplePendulum::Physical& q)
{
    Matrix4 m;
    for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) m(j, k) = j == k ? c.inertia[j] : c.a[j][k] * std::cos(q.th[j] - q.th[k]);
        m(j, 3) = m(3, j) = c.h[j] * std::cos(q.th[j]);
    }
    m(3, 3) = c.total;
    return m;
}

// q = T p: the physical coordinates from the controller's p = (x1, x3, x5, x7); th1 = x5,
// th2 = x3 + x5, th3 = x1 + x3 + x5, xc = x7.
Matrix4 toPhysicalMap()
{
    Matrix4 t;
    t << 0, 0, 1, 0,  //
        0, 1, 1, 0,   //
        1, 1, 1, 0,   //
        0, 0, 0, 1;
    return t;
}
}  // namespace

CartTriplePendulum::CartTriplePendulum(const Parameters& p) : p_(p) {}

CartTriplePendulum::Physical CartTriplePendulum::toPhysical(const State& x)
{
    Physical q;
    q.th = {x[4], x[2] + x[4], x[0] + x[2] + x[4]};
    q.dth = {x[5], x[3] + x[5], x[1] + x[3] + x[5]};
    q.xc = x[6];
    q.dxc = x[7];
    return q;
}

State CartTriplePendulum::fromPhysical(const Physical& q)
{
    return {
        q.th[2] - q.th[1], q.dth[2] - q.dth[1], q.th[1] - q.th[0], q.dth[1] - q.dth[0], q.th[0], q.dth[0], q.xc, q.dxc};
}

Dynamics CartTriplePendulum::dynamics(const State& x) const
{
    const Chain c = chain(p_);
    const Physical q = toPhysical(x);
    // M q'' = r + e_xc u with the Coriolis/centrifugal and gravity terms of the Euler–Lagrange
    // equations moved to the right:
    //   r_j  = −Σ_{k≠j} a_jk sin(th_j − th_k) th_k'² + g h_j sin th_j   (rods),
    //   r_xc = Σ_j h_j sin th_j th_j'²                                  (cart).
    Eigen::Matrix<double, 4, 2> rhs;
    rhs.setZero();
    for (int j = 0; j < 3; ++j) {
        double r = p_.g * c.h[j] * std::sin(q.th[j]);
        for (int k = 0; k < 3; ++k)
            if (k != j) r -= c.a[j][k] * std::sin(q.th[j] - q.th[k]) * q.dth[k] * q.dth[k];
        rhs(j, 0) = r;
        rhs(3, 0) += c.h[j] * std::sin(q.th[j]) * q.dth[j] * q.dth[j];
    }
    rhs(3, 1) = 1.0;  // per unit force u
    // M is symmetric positive definite (a kinetic energy): Cholesky, fixed size, no heap.
    const Eigen::Matrix<double, 4, 2> acc = physicalMass(c, q).llt().solve(rhs);

    // Controller coordinates: x1'' = th3'' − th2'', x3'' = th2'' − th1'', x5'' = th1'', x7'' = xc''.
    Dynamics d;
    for (int col = 0; col < 2; ++col) {
        SubVec& out = col == 0 ? d.f : d.b;
        out = {acc(2, col) - acc(1, col), acc(1, col) - acc(0, col), acc(0, col), acc(3, col)};
    }
    return d;
}

std::array<double, kMaxSubsystems * kMaxSubsystems> CartTriplePendulum::massMatrix(const State& x) const
{
    // Carried to the controller's coordinates by q = T p: M_p = Tᵀ M_q T.
    const Matrix4 t = toPhysicalMap();
    const Matrix4 mp = t.transpose() * physicalMass(chain(p_), toPhysical(x)) * t;
    std::array<double, kMaxSubsystems * kMaxSubsystems> out{};
    for (int r = 0; r < 4; ++r)
        for (int col = 0; col < 4; ++col) out[4 * r + col] = mp(r, col);
    return out;
}

double CartTriplePendulum::energy(const State& x) const
{
    const Chain c = chain(p_);
    const Physical q = toPhysical(x);
    const Vector4 v(q.dth[0], q.dth[1], q.dth[2], q.dxc);
    double potential = 0.0;
    for (int j = 0; j < 3; ++j) potential += p_.g * c.h[j] * std::cos(q.th[j]);
    return 0.5 * v.dot(physicalMass(c, q) * v) + potential;
}

SubVec CartTriplePendulum::slopeBounds() const
{
    // Linearised at upright and tilted rigidly (every th_j = θ, at rest): M(0) q'' = g (h1, h2,
    // h3, 0) θ, so c_i0 = g |(M(0)⁻¹ (h1, h2, h3, 0))_i|. The same rule gives the cart double
    // pendulum's c10 = 294.30 and c20 = 98.10 and the Pendubot's 66.97 and 68.68.
    const Chain c = chain(p_);
    const Vector4 gravity(c.h[0], c.h[1], c.h[2], 0.0);
    const Vector4 acc = p_.g * physicalMass(c, Physical{}).llt().solve(gravity);
    return {std::abs(acc(0)), std::abs(acc(1)), std::abs(acc(2)), std::abs(acc(3))};
}

std::vector<PlantParameter> CartTriplePendulum::parameters() const
{
    return {
        {"M", "M", "kg", "Mass of the cart", p_.cartMass},
        {"m1", "m1", "kg", "Mass of the lower rod (uniform)", p_.m1},
        {"m2", "m2", "kg", "Mass of the middle rod (uniform)", p_.m2},
        {"m3", "m3", "kg", "Mass of the upper rod (uniform)", p_.m3},
        {"l1", "l1", "m", "Length of the lower rod", p_.l1},
        {"l2", "l2", "m", "Length of the middle rod", p_.l2},
        {"l3", "l3", "m", "Length of the upper rod", p_.l3},
        {"g", "g", "m/s²", "Gravitational acceleration", p_.g},
    };
}

std::span<const EnvelopeLimit> CartTriplePendulum::envelope() const
{
    static constexpr EnvelopeLimit kLimits[] = {
        {"lower rod", EnvelopeKind::Angle, {0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0}},
        {"middle rod", EnvelopeKind::Angle, {0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0}},
        {"upper rod", EnvelopeKind::Angle, {1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0}},
        {"cart", EnvelopeKind::Track, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0}},
    };
    return kLimits;
}

PlantPose CartTriplePendulum::pose(const State& x) const
{
    const Physical q = toPhysical(x);
    const std::array<double, 3> l{p_.l1, p_.l2, p_.l3};
    PlantPose pose;
    pose.onCart = true;
    pose.chainSize = 4;  // the cart's pivot, joints 2 and 3, the tip
    pose.chain[0] = {q.xc, 0.0};
    for (int j = 0; j < 3; ++j)
        pose.chain[j + 1] = {pose.chain[j].x + l[j] * std::sin(q.th[j]), pose.chain[j].y + l[j] * std::cos(q.th[j])};
    return pose;
}

std::string CartTriplePendulum::stateName(int j) const
{
    static const char* names[] = {"x1 = θ3 − θ2 (upper rod relative to middle)",
                                  "x2 = x1' (its rate)",
                                  "x3 = θ2 − θ1 (middle rod relative to lower)",
                                  "x4 = x3' (its rate)",
                                  "x5 = θ1 (lower rod from upright)",
                                  "x6 = θ1' (its rate)",
                                  "x7 = cart position",
                                  "x8 = cart velocity"};
    if (j < 0 || j >= states()) throw std::out_of_range("the cart triple pendulum has 8 states");
    return names[j];
}

std::string CartTriplePendulum::stateUnit(int j) const
{
    static const char* units[] = {"rad", "rad/s", "rad", "rad/s", "rad", "rad/s", "m", "m/s"};
    if (j < 0 || j >= states()) throw std::out_of_range("the cart triple pendulum has 8 states");
    return units[j];
}

}  // namespace hsmc::core
