// SPDX-License-Identifier: MIT
#pragma once
// One control sample of one controller: row k of a trace (SPEC §6) — the true plant's x(t_k), what
// the controller saw of it, the u computed from that, held over [t_k, t_k + Ts), and the u the
// plant received. A plain struct: it crosses threads by copy.
#include "control/SlidingModeController.h"

namespace hsmc::core {

struct Sample {
    double t = 0.0;         ///< t_k, s
    State x{};              ///< x(t_k), controller coordinates
    ControlOutput control;  ///< u(t_k) and its parts, s_i, S_i, eta
    SubVec d{};             ///< mismatch d_i held over this sample
    /// What the controller saw of x(t_k) (sim/TruePlant.h: delayed, noisy or quantised); x itself
    /// when the plant is ideal.
    State seen{};
    /// The input the plant received at t_k, after saturation, delay and lag; control.u when the
    /// actuator is ideal.
    double uApplied = 0.0;
    /// Σ α_i (x'_{2i} − f_i(x) − b_i(x)·u): all the nominal model misses of the true plant's
    /// accelerations at x(t_k) with the controller's u, weighted as S_n weighs them — d_i plus
    /// what the parameter errors, friction and actuator add. The law's Lyapunov argument holds
    /// while its magnitude is at most control.lumpedBound (D = Σ |α_i| dbar_i).
    double effectiveMismatch = 0.0;
};

}  // namespace hsmc::core
