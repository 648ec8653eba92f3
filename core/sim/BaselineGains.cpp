// SPDX-License-Identifier: MIT
#include "sim/BaselineGains.h"

#include <array>

namespace hsmc::core {

namespace {
// SMC's weights a_i = alpha_i / alpha_1 of the paper's lambdas: the aggregated surface is the
// hierarchy's top surface scaled by 1/alpha_1, so the two laws differ in the law alone (one
// boundary-layer term instead of the reaching, switching and mismatch terms).
// Pendubot: alpha = (1.826, 1). Cart double pendulum: alpha = (0.819·0.317, 0.317, 1).
const std::array<BaselineGains, 2> kGains{{
    {"pendubot", LqrParams{{10.0, 1.0, 10.0, 1.0, 0.0, 0.0}, 1.0}, SmcParams{{1.0, 1.0 / 1.826, 0.0}, 2.0, 0.05},
     SuperTwistingParams{4.7, 11.0}},
    {"cart-double-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0, 100.0, 10.0}, 1.0},
     SmcParams{{1.0, 1.0 / 0.819, 1.0 / (0.819 * 0.317)}, 2.0, 0.05}, SuperTwistingParams{4.7, 11.0}},
}};
}  // namespace

const BaselineGains* baselineGains(std::string_view plantId)
{
    for (const BaselineGains& g : kGains)
        if (g.plant == plantId) return &g;
    return nullptr;
}

}  // namespace hsmc::core
