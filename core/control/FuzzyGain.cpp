// SPDX-License-Identifier: MIT
#include "control/FuzzyGain.h"

namespace hsmc::core {

std::array<double, kFuzzySets> FuzzyGain::memberships(const FuzzyParams& f, double z)
{
    const auto& p = f.peaks;
    std::array<double, kFuzzySets> mu{};
    constexpr int last = kFuzzySets - 1;
    if (z <= p[0]) {
        mu[0] = 1.0;
        return mu;
    }
    if (z >= p[last]) {
        mu[last] = 1.0;
        return mu;
    }
    // z lies in exactly one interval [p_j, p_{j+1}): the two sets peaking at its ends share it.
    int j = 0;
    while (z >= p[j + 1]) ++j;
    const double w = (z - p[j]) / (p[j + 1] - p[j]);
    mu[j] = 1.0 - w;
    mu[j + 1] = w;
    return mu;
}

double FuzzyGain::eta(const FuzzyParams& f, double sScale, double Sn)
{
    const auto mu = memberships(f, Sn / sScale);
    double num = 0.0, den = 0.0;
    for (int j = 0; j < kFuzzySets; ++j) {
        num += mu[j] * f.centres[j];
        den += mu[j];
    }
    return f.k1 * num / den;
}

}  // namespace hsmc::core
