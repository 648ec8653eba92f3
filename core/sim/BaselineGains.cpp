// SPDX-License-Identifier: MIT
#include "sim/BaselineGains.h"

#include <array>

namespace hsmc::core {

namespace {
// SMC's weights a_i = alpha_i / alpha_1 of the paper's lambdas: the aggregated surface is the
// hierarchy's top surface scaled by 1/alpha_1, so the two laws differ in the law alone (one
// boundary-layer term instead of the reaching, switching and mismatch terms).
// Pendubot: alpha = (1.826, 1). Cart double pendulum: alpha = (0.819·0.317, 0.317, 1).
const std::array<BaselineGains, 5> kGains{{
    {"pendubot", LqrParams{{10.0, 1.0, 10.0, 1.0, 0.0, 0.0}, 1.0}, SmcParams{{1.0, 1.0 / 1.826, 0.0}, 2.0, 0.05},
     SuperTwistingParams{4.7, 11.0}},
    {"cart-double-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0, 100.0, 10.0}, 1.0},
     SmcParams{{1.0, 1.0 / 0.819, 1.0 / (0.819 * 0.317)}, 2.0, 0.05}, SuperTwistingParams{4.7, 11.0}},
    // The lab's own plants, from their default cases' lambdas (core/sim/PaperCases.cpp). Cart-pole:
    // alpha = (1, 1). Rotary pendulum: alpha = (1.2, 1); its b(0) is about 3600 (a light pendulum
    // on a small motor), so R = 1000 keeps LQR's gain where a 1 ms sample still holds it (R = 1
    // asks for 1000 N·m and diverges within 5 ms). Cart triple pendulum: alpha = (λ1λ2λ3, λ2λ3,
    // λ3, 1) with λ = (2.15, 0.95, 1.29); every state weighted (a zero weight on the cart leaves
    // its marginal mode undetectable and no stabilising gain).
    {"cart-pole", LqrParams{{10.0, 1.0, 10.0, 1.0}, 1.0}, SmcParams{{1.0, 1.0}, 2.0, 0.05},
     SuperTwistingParams{4.7, 11.0}},
    {"furuta-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0}, 1000.0}, SmcParams{{1.0, 1.0 / 1.2}, 2.0, 0.05},
     SuperTwistingParams{4.7, 11.0}},
    {"cart-triple-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0, 10.0, 1.0, 100.0, 10.0}, 1.0},
     SmcParams{{1.0, 1.0 / 2.15, 1.0 / (2.15 * 0.95), 1.0 / (2.15 * 0.95 * 1.29)}, 2.0, 0.05},
     SuperTwistingParams{4.7, 11.0}},
}};
}  // namespace

const BaselineGains* baselineGains(std::string_view plantId)
{
    for (const BaselineGains& g : kGains)
        if (g.plant == plantId) return &g;
    return nullptr;
}

}  // namespace hsmc::core
