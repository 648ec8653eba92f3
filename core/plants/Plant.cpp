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

double Plant::referenceKick(int i) const
{
    const int n = subsystems();
    if (i < 0 || i >= n) return 0.0;
    const auto m = massMatrix(State{});
    const double perSecond2 = stateUnit(2 * i) == "m" ? 10.0 * reach() : 10.0;
    return m[static_cast<std::size_t>(i * n + i)] * perSecond2;
}

int Plant::drivenCoordinate() const
{
    const SubVec dir = inputDirection();
    int best = 0;
    for (int i = 1; i < subsystems(); ++i)
        if (std::abs(dir[i]) > std::abs(dir[best])) best = i;
    return best;
}

std::vector<std::string> plantIds()
{
    std::vector<std::string> ids;
    for (const PlantEntry& e : plantRegistry()) ids.emplace_back(e.id);
    return ids;
}

std::string plantIdList()
{
    std::string list;
    for (const PlantEntry& e : plantRegistry()) list += (list.empty() ? "" : ", ") + std::string(e.id);
    return list;
}

std::shared_ptr<const Plant> makePlant(std::string_view id, const std::map<std::string, double>& overrides)
{
    for (const PlantEntry& e : plantRegistry())
        if (e.id == id) return e.make(overrides);
    throw std::invalid_argument("unknown plant '" + std::string(id) + "' (known: " + plantIdList() + ")");
}

}  // namespace hsmc::core
