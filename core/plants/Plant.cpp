// SPDX-License-Identifier: MIT
#include "plants/Plant.h"

#include "plants/CartDoublePendulum.h"
#include "plants/Pendubot.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsmc::core {

namespace {
// M⁻¹ Q for the fixed size N (no heap, unrolled): M is symmetric positive definite.
template <int N>
SubVec solveMass(const std::array<double, kMaxSubsystems * kMaxSubsystems>& m, const SubVec& Q)
{
    using Matrix = Eigen::Matrix<double, N, N, Eigen::RowMajor>;
    using Vector = Eigen::Matrix<double, N, 1>;
    const Vector a = Eigen::Map<const Matrix>(m.data()).llt().solve(Eigen::Map<const Vector>(Q.data()));
    SubVec out{};
    for (int i = 0; i < N; ++i) out[i] = a[i];
    return out;
}
}  // namespace

SubVec Plant::forcedAcceleration(const State& x, const SubVec& Q) const
{
    const auto m = massMatrix(x);
    switch (subsystems()) {
        case 1:
            return solveMass<1>(m, Q);
        case 2:
            return solveMass<2>(m, Q);
        default:
            return solveMass<3>(m, Q);
    }
}

std::vector<std::string> plantIds()
{
    return {"pendubot", "cart-double-pendulum"};
}

namespace {
// Applies overrides to the named fields of a parameter struct; every value must be > 0.
template <typename Params>
void applyOverrides(Params& p, std::string_view plant, const std::map<std::string, double>& overrides,
                    const std::vector<std::pair<std::string, double Params::*>>& fields)
{
    for (const auto& entry : overrides) {
        // Not a structured binding: clang 14 cannot capture one in a lambda.
        const std::string& name = entry.first;
        const double value = entry.second;
        auto it = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == name; });
        if (it == fields.end())
            throw std::invalid_argument("unknown parameter '" + name + "' for plant " + std::string(plant));
        if (!std::isfinite(value) || value <= 0.0)
            throw std::invalid_argument("plant parameter '" + name + "' must be a finite number > 0");
        p.*(it->second) = value;
    }
}
}  // namespace

std::shared_ptr<const Plant> makePlant(std::string_view id, const std::map<std::string, double>& overrides)
{
    if (id == "pendubot") {
        Pendubot::Parameters p;
        using P = Pendubot::Parameters;
        applyOverrides(p, id, overrides,
                       {{"theta1", &P::theta1},
                        {"theta2", &P::theta2},
                        {"theta3", &P::theta3},
                        {"theta4", &P::theta4},
                        {"theta5", &P::theta5},
                        {"g", &P::g}});
        if (p.theta1 * p.theta2 - p.theta3 * p.theta3 <= 0.0)
            throw std::invalid_argument("Pendubot parameters need θ1·θ2 > θ3² (a positive-definite inertia)");
        return std::make_shared<Pendubot>(p);
    }
    if (id == "cart-double-pendulum") {
        CartDoublePendulum::Parameters p;
        using P = CartDoublePendulum::Parameters;
        applyOverrides(
            p, id, overrides,
            {{"M", &P::cartMass}, {"m1", &P::m1}, {"m2", &P::m2}, {"l1", &P::l1}, {"l2", &P::l2}, {"g", &P::g}});
        return std::make_shared<CartDoublePendulum>(p);
    }
    throw std::invalid_argument("unknown plant '" + std::string(id) + "' (known: pendubot, cart-double-pendulum)");
}

}  // namespace hsmc::core
