// SPDX-License-Identifier: MIT
#include "sim/PaperCases.h"

#include <stdexcept>
#include <string>

namespace hsmc::core {

namespace {
// Pendubot: x0 = [q1 − π/2, q1', q2, q2'] from the paper's X0 = [π/2 + 0.1, 0.1, −0.1, −0.2].
// Cart double pendulum: x0 in the controller's coordinates (x1 = θ2 − θ1, x3 = θ1, x5 = x).
// Cart-pole (x1 = pole angle, x3 = cart) and rotary pendulum (x1 = pendulum angle, x3 = arm
// angle): plants the paper does not treat; their rows are the lab's own default cases, with the
// paper's mismatch bounds dbar = 0.2. Their λ1 lies above the singular weight b2(0)/|b1(0)| (2/3
// and 1.012), so Σ α_i b_i(0) is negative, as on the Pendubot.
// Cart triple pendulum (not in the paper): x1 = θ3 − θ2, x3 = θ2 − θ1, x5 = θ1, x7 = x; x0 puts
// the rods at θ = (0.02, −0.01, 0.01) rad. Its gains were chosen on the linearisation at the
// upright (every closed-loop eigenvalue's real part ≤ −3.2 1/s without the switching terms) and
// checked in simulation under both controllers with the disturbance on.
constexpr std::array<PaperCase, 5> kCases{{
    {"pendubot",
     {5.807, 7.346, 0.0},
     {1.826, 0.0},
     3.687,
     1.427,
     {0.2, 0.2, 0.0},
     {0.1, 0.1, -0.1, -0.2, 0.0, 0.0},
     5.0,
     "Vu, Huang & Tran (2019), section 5.1",
     true},
    {"cart-double-pendulum",
     {7.317, 3.876, 1.956},
     {0.819, 0.317},
     3.502,
     8.691,
     {0.2, 0.2, 0.2},
     {-0.1, 0.0, 0.1, 0.0, 0.1, 0.0},
     6.0,
     "Vu, Huang & Tran (2019), section 5.2",
     true},
    {"cart-pole",
     {5.0, 0.6, 0.0},
     {1.0, 0.0},
     3.0,
     1.0,
     {0.2, 0.2, 0.0},
     {0.15, 0.0, 0.0, 0.0, 0.0, 0.0},
     10.0,
     "the lab's default case for the cart-pole, tuned by hand (not from the paper)",
     false},
    {"furuta-pendulum",
     {10.0, 5.0, 0.0},
     {1.2, 0.0},
     20.0,
     1.0,
     {0.2, 0.2, 0.0},
     {0.15, 0.0, 0.0, 0.0, 0.0, 0.0},
     5.0,
     "the lab's default case for the rotary pendulum, tuned by hand (not from the paper)",
     false},
    {"cart-triple-pendulum",
     {14.3, 0.29, 3.58, 0.93},
     {2.15, 0.95, 1.29},
     9.2,
     1.0,
     {0.2, 0.2, 0.2, 0.2},
     {0.02, 0.0, -0.03, 0.0, 0.02, 0.0, 0.0, 0.0},
     6.0,
     "the lab's default, chosen on the linearisation at the upright and checked in simulation",
     false},
}};
}  // namespace

std::span<const PaperCase> paperCases()
{
    return kCases;
}

const PaperCase& paperCase(std::string_view plantId)
{
    for (const PaperCase& c : kCases)
        if (c.plant == plantId) return c;
    throw std::invalid_argument("no paper case for plant '" + std::string(plantId) + "'");
}

}  // namespace hsmc::core
