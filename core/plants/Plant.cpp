// SPDX-License-Identifier: MIT
#include "plants/Plant.h"

#include "plants/PlantRegistry.h"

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
        case 3:
            return solveMass<3>(m, Q);
        case 4:
            return solveMass<4>(m, Q);
        default:
            return solveMass<kMaxSubsystems>(m, Q);
    }
}

std::vector<std::string> plantIds()
{
    std::vector<std::string> ids;
    for (const PlantEntry& e : plantRegistry()) ids.emplace_back(e.id);
    return ids;
}

std::shared_ptr<const Plant> makePlant(std::string_view id, const std::map<std::string, double>& overrides)
{
    for (const PlantEntry& e : plantRegistry())
        if (e.id == id) return e.make(overrides);
    std::string known;
    for (const PlantEntry& e : plantRegistry()) known += (known.empty() ? "" : ", ") + std::string(e.id);
    throw std::invalid_argument("unknown plant '" + std::string(id) + "' (known: " + known + ")");
}

}  // namespace hsmc::core
