// SPDX-License-Identifier: MIT
#pragma once
// LQR, the textbook baseline: u = −K x with K = R⁻¹ Bᵀ X, X the stabilising solution of the
// Riccati equation (control/Riccati.h) for the plant linearised at upright
// (control/Linearisation.h) and the weights Q = diag(lqr_q1 .. lqr_q2n), R = lqr_r.
// The linearisation is made once, from the plant the lane runs; new weights (setParams)
// recompute K, and weights for which no stabilising gain exists are refused with the reason.
// The output still carries the hierarchical surfaces of the lane's c and lambda (LQR does not
// use them) so the surface plots compare lanes; u's hierarchical parts are 0.
#include "control/Linearisation.h"
#include "control/Riccati.h"
#include "control/SlidingModeController.h"

namespace hsmc::core {

class Lqr final : public SlidingModeController {
public:
    /// Throws std::invalid_argument when p is invalid or no stabilising gain exists.
    Lqr(const ControllerParams& p, const Plant& plant);
    [[nodiscard]] std::string_view id() const override { return "lqr"; }
    [[nodiscard]] std::string_view displayName() const override { return "LQR"; }
    [[nodiscard]] double switchingGain(double) const override { return 0.0; }
    [[nodiscard]] ControlOutput compute(const State& x, const Dynamics& fb) const override;
    [[nodiscard]] ControlOutput step(const State& x, const Dynamics& fb, ControllerMemory&, double) const override
    {
        return compute(x, fb);
    }
    void setParams(const ControllerParams& p) override;

    [[nodiscard]] const LinearModel& linearisation() const { return model_; }
    /// The Riccati solution for the current weights (its gain, residual and slowest pole).
    [[nodiscard]] const CareSolution& solution() const { return solution_; }

private:
    [[nodiscard]] CareSolution solveFor(const ControllerParams& p) const;

    LinearModel model_;
    CareSolution solution_;
    State gain_{};  ///< K, zero past 2n
};

}  // namespace hsmc::core
