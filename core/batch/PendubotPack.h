// SPDX-License-Identifier: MIT
#pragma once
// The batch kernel's data: up to kPackSlots Pendubot lanes side by side, one column per lane slot
// (structure of arrays, so that a vector register holds one quantity of several lanes), and the
// one sample of integration the SIMD code does on them. Private to core/batch.
//
// This header is included by the per-instruction-set translation units (PendubotPackSse2.cpp,
// PendubotPackAvx2.cpp, compiled with their own flags), so it holds plain data only: an inline
// function or template here would be compiled once per flag set and the linker would keep any one
// of the copies for both paths (the one-definition rule), which may be the AVX2 one.

namespace hsmc::core::detail {

/// Lane slots of one pack: a multiple of every vector width the kernel is built for (2 and 4).
inline constexpr int kPackSlots = 8;

struct PendubotPack {
    // Per slot, written by the caller before step and read after it.
    alignas(64) double x[4][kPackSlots];  ///< x(t_k) in, x(t_k + Ts) out
    alignas(64) double u[kPackSlots];     ///< the input held over the sample
    alignas(64) double d[2][kPackSlots];  ///< the mismatch held over the sample
    /// f(x), b(x) at x(t_k): RK4's first stage of the first substep, as the scalar simulator
    /// takes it from the controller's call instead of evaluating it again.
    alignas(64) double f[2][kPackSlots];
    alignas(64) double b[2][kPackSlots];
    // Per slot, set when a run takes the slot.
    alignas(64) double theta[5][kPackSlots];  ///< θ1..θ5 of the lane's plant
    alignas(64) double g[kPackSlots];         ///< gravity
    alignas(64) double h[kPackSlots];         ///< RK4 step Ts / substeps
    int substeps[kPackSlots] = {};            ///< RK4 steps in one sample
    bool active[kPackSlots] = {};             ///< a run holds the slot (vectors of idle slots are skipped)
};

/// One control sample of every active slot: `substeps` steps of odeint's runge_kutta4 with the
/// input u and the mismatch d held, the Pendubot's dynamics as Pendubot::dynamics computes them,
/// operation for operation (so every lane is bit-identical to the scalar simulator's step).
void stepPendubotPackSse2(PendubotPack& pack);
void stepPendubotPackAvx2(PendubotPack& pack);

}  // namespace hsmc::core::detail
