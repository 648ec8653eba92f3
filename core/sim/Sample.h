// SPDX-License-Identifier: MIT
#pragma once
// One control sample of one controller: row k of a trace (SPEC §6) — x(t_k) and the u
// computed from it, held over [t_k, t_k + Ts). A plain struct: it crosses threads by copy.
#include "control/SlidingModeController.h"

namespace hsmc::core {

struct Sample {
    double t = 0.0;         ///< t_k, s
    State x{};              ///< x(t_k), controller coordinates
    ControlOutput control;  ///< u(t_k) and its parts, s_i, S_i, eta
    SubVec d{};             ///< mismatch d_i held over this sample
};

}  // namespace hsmc::core
