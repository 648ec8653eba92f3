// SPDX-License-Identifier: MIT
#pragma once
// Conventional (single-surface) sliding mode control with a boundary layer, the baseline the
// hierarchy is measured against. One aggregated surface of the subsystem surfaces
//   s = Σ a_i s_i,  s_i = c_i x_{2i−1} + x_{2i},  a_1 = 1 (the normalisation), a_2.. = smc_a2..
// and the law that makes s' = −K·sat(s/φ) for the nominal plant:
//   u = [ −Σ a_i (c_i x_{2i} + f_i) − K·sat(s/φ) ] / Σ a_i b_i.
// Outside the layer |s| ≥ φ it is the relay K·sgn(s); inside it is the linear K·s/φ, which is
// what removes the chattering and costs the exact sliding (s stays in a band of width ~φ).
// No layers: the weights are fixed numbers, not the products of the hierarchy's lambdas.
// Output: surfaces.s are the s_i, surfaces.alpha the a_i, surfaces.Sn and the last layer the
// aggregated s (layer i is Σ_{j≤i} a_j s_j); uSwitching is the boundary-layer term, eta = K,
// denominator = Σ a_i b_i (singular below singularThreshold, as the hierarchical law).
#include "control/SlidingModeController.h"

namespace hsmc::core {

class ConventionalSmc final : public SlidingModeController {
public:
    using SlidingModeController::SlidingModeController;
    [[nodiscard]] std::string_view id() const override { return "smc"; }
    [[nodiscard]] std::string_view displayName() const override { return "SMC"; }
    [[nodiscard]] double switchingGain(double) const override { return p_.smc.k; }
    [[nodiscard]] ControlOutput compute(const State& x, const Dynamics& fb) const override;
    [[nodiscard]] ControlOutput step(const State& x, const Dynamics& fb, ControllerMemory&, double) const override
    {
        return compute(x, fb);
    }
};

}  // namespace hsmc::core
