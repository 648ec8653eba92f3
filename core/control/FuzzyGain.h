// SPDX-License-Identifier: MIT
#pragma once
// HRFSMC's switching gain eta(S_n) (SPEC §3, Table 1, eq. 17): a one-input fuzzy system with
// seven triangular sets on z = S_n / S_scale and centre-average defuzzification.
#include "control/ControllerParams.h"

namespace hsmc::core {

class FuzzyGain {
public:
    /// Memberships mu_j(z) of the seven sets A..G. Each triangle rises from its left
    /// neighbour's peak to its own and falls to its right neighbour's; A and G are shoulders
    /// (membership 1 below p1 and above p7). For increasing peaks they sum to 1 for every z.
    [[nodiscard]] static std::array<double, kFuzzySets> memberships(const FuzzyParams& f, double z);

    /// eta(S_n) = k1 · Σ beta_j y_j / Σ beta_j with beta_j = mu_j(S_n / sScale).
    [[nodiscard]] static double eta(const FuzzyParams& f, double sScale, double Sn);
};

}  // namespace hsmc::core
