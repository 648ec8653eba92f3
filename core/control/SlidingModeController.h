// SPDX-License-Identifier: MIT
#pragma once
// The hierarchical robust sliding mode law shared by HRSMC and HRFSMC (SPEC §2):
//
//   u = [ −Σ alpha_i (c_i x_{2i} + f_i) − k S_n − eta·sgn(S_n) − D·m(S_n) ] / Σ alpha_i b_i
//
// with D = Σ |alpha_i| dbar_i and m = sgn, sat(·/S_scale) or 0 (the mismatch-term choice).
// HRSMC uses a constant eta; HRFSMC replaces it with the fuzzy eta(S_n) (SPEC §3).
// A controller holds parameters only; compute() and step() are const and re-entrant. What a law
// carries between samples lives in the simulator's state (control/ControllerMemory.h).
#include "control/ControllerMemory.h"
#include "control/ControllerParams.h"
#include "control/HierarchicalSurfaces.h"

#include <memory>
#include <string_view>

namespace hsmc::core {

class Plant;

/// u and what it is made of, at one sample instant.
struct ControlOutput {
    double u = 0.0;            ///< control input, N·m or N (0 when singular)
    double uEquivalent = 0.0;  ///< −Σ alpha_i (c_i x_{2i} + f_i) / Σ alpha_i b_i
    double uReaching = 0.0;    ///< −k S_n / Σ alpha_i b_i
    double uSwitching = 0.0;   ///< −eta sgn(S_n) / Σ alpha_i b_i
    double uMismatch = 0.0;    ///< −D m(S_n) / Σ alpha_i b_i
    SurfaceValues surfaces{};  ///< s_i, S_i, alpha_i, S_n
    double eta = 0.0;          ///< switching gain applied (HRFSMC: eta(S_n))
    double lumpedBound = 0.0;  ///< D = Σ |alpha_i| dbar_i
    double denominator = 0.0;  ///< Σ alpha_i b_i (conventional SMC: Σ a_i b_i)
    bool singular = false;     ///< |Σ alpha_i b_i| < singularThreshold: u was not computed
};

class SlidingModeController {
public:
    /// Throws std::invalid_argument with validate()'s message when p is not usable.
    explicit SlidingModeController(const ControllerParams& p);
    virtual ~SlidingModeController() = default;

    [[nodiscard]] virtual std::string_view id() const = 0;           ///< "hrsmc" / "hrfsmc"
    [[nodiscard]] virtual std::string_view displayName() const = 0;  ///< "HRSMC" / "HRFSMC"
    /// The switching gain at S_n: eta (HRSMC) or eta(S_n) (HRFSMC).
    [[nodiscard]] virtual double switchingGain(double Sn) const = 0;

    /// The law at state x, given f(x), b(x) of the plant (no memory: a law with memory reads it
    /// as zero, its value at reset).
    [[nodiscard]] virtual ControlOutput compute(const State& x, const Dynamics& fb) const;
    /// One control sample as the simulator runs it: u(t_k) from x(t_k), f, b and this lane's
    /// memory at t_k, which the law leaves as it must be at t_{k+1} = t_k + ts (s). HRSMC and
    /// HRFSMC keep no memory: compute(x, fb), memory untouched.
    [[nodiscard]] virtual ControlOutput step(const State& x, const Dynamics& fb, ControllerMemory& memory,
                                             double ts) const
    {
        (void)memory;
        (void)ts;
        return compute(x, fb);
    }
    /// How many entries of ControllerMemory the law uses (at most kControllerMemory).
    [[nodiscard]] virtual int memorySize() const { return 0; }

    [[nodiscard]] const ControllerParams& params() const { return p_; }
    /// Replaces the parameters; throws std::invalid_argument (leaving them unchanged) if invalid
    /// (LQR: also when its gain cannot be computed for the new weights).
    virtual void setParams(const ControllerParams& p);

protected:
    ControllerParams p_;
};

/// The controller with this ControllerKind id for the given plant ("hrsmc", "hrfsmc", "lqr",
/// "smc", "super-twisting"; LQR linearises the plant, the others do not read it); throws
/// std::invalid_argument for another id, invalid parameters or an LQR gain that cannot be computed.
[[nodiscard]] std::unique_ptr<SlidingModeController> makeController(std::string_view id, const ControllerParams& p,
                                                                    const Plant& plant);

/// sgn with sgn(0) = 0.
[[nodiscard]] constexpr double sgn(double v)
{
    return (v > 0.0) - (v < 0.0);
}
/// sat(v) = clamp(v, −1, 1).
[[nodiscard]] constexpr double sat(double v)
{
    return v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v);
}

}  // namespace hsmc::core
