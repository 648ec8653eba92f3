// SPDX-License-Identifier: MIT
#pragma once
// Super-twisting (second-order) sliding mode control on the hierarchy's top surface S_n
// (control/HierarchicalSurfaces.h, the lane's c and lambda):
//   u = [ −Σ alpha_i (c_i x_{2i} + f_i) − k1·|S_n|^½ sgn(S_n) − v ] / Σ alpha_i b_i,
//   v' = k2·sgn(S_n),
// so the nominal S_n' = −k1|S_n|^½ sgn(S_n) − v + Σ alpha_i d_i: the switching is integrated
// into v, u is continuous and S_n, S_n' reach zero together in finite time when the mismatch's
// rate is bounded, |d/dt Σ alpha_i d_i| ≤ L, and the gains satisfy Levant's sufficient choice
// k2 = 1.1 L, k1 = 1.5 √L (the help's method page, section 9, gives the defaults).
//
// Memory (ControllerMemory): v[0] = v, in the units of S_n' (rad/s² or m/s²), zero at reset,
// advanced once per control sample by forward Euler: v(t_k + ts) = v(t_k) + ts·k2·sgn(S_n(t_k)).
// compute() (no memory) reads v = 0. Output: uReaching is the k1 term, uSwitching the −v term,
// eta = k1.
#include "control/SlidingModeController.h"

namespace hsmc::core {

class SuperTwisting final : public SlidingModeController {
public:
    using SlidingModeController::SlidingModeController;
    [[nodiscard]] std::string_view id() const override { return "super-twisting"; }
    [[nodiscard]] std::string_view displayName() const override { return "Super-twisting"; }
    [[nodiscard]] double switchingGain(double) const override { return p_.twisting.k1; }
    [[nodiscard]] ControlOutput compute(const State& x, const Dynamics& fb) const override { return law(x, fb, 0.0); }
    [[nodiscard]] ControlOutput step(const State& x, const Dynamics& fb, ControllerMemory& memory,
                                     double ts) const override;
    [[nodiscard]] int memorySize() const override { return 1; }

private:
    [[nodiscard]] ControlOutput law(const State& x, const Dynamics& fb, double v) const;
};

}  // namespace hsmc::core
