// SPDX-License-Identifier: MIT
#include "sim/BaselineGains.h"

#include <array>

namespace hsmc::core {

namespace {
// SMC's surface weights are not here: paperParams derives them from the case's lambdas
// (sim/Scenario.cpp), so they follow the case. Each row: LQR's weights, SMC's K and φ,
// super-twisting's k1 and k2.
const std::array<BaselineGains, 5> kGains{{
    {"pendubot", LqrParams{{10.0, 1.0, 10.0, 1.0, 0.0, 0.0}, 1.0}, 2.0, 0.05, SuperTwistingParams{4.7, 11.0}},
    {"cart-double-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0, 100.0, 10.0}, 1.0}, 2.0, 0.05,
     SuperTwistingParams{4.7, 11.0}},
    // The lab's own plants. The rotary pendulum's b(0) is about 3600 (a light pendulum on a small
    // motor), so R = 1000 keeps LQR's gain where a 1 ms sample still holds it (R = 1 asks for
    // 1000 N·m and diverges within 5 ms). The cart triple pendulum: every state weighted (a zero
    // weight on the cart leaves its marginal mode undetectable and no stabilising gain).
    {"cart-pole", LqrParams{{10.0, 1.0, 10.0, 1.0}, 1.0}, 2.0, 0.05, SuperTwistingParams{4.7, 11.0}},
    {"furuta-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0}, 1000.0}, 2.0, 0.05, SuperTwistingParams{4.7, 11.0}},
    {"cart-triple-pendulum", LqrParams{{10.0, 1.0, 10.0, 1.0, 10.0, 1.0, 100.0, 10.0}, 1.0}, 2.0, 0.05,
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
