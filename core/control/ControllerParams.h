// SPDX-License-Identifier: MIT
#pragma once
// Every tunable of every controller in one copyable struct (HRSMC and HRFSMC, SPEC §2–3, and the
// baselines LQR, conventional SMC and super-twisting), plus the one place that validates them and
// addresses them by name (for sliders, the command line and presets).
#include "model/Types.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hsmc::core {

/// How the lumped mismatch bound D enters the law (SPEC §3).
enum class MismatchTerm {
    Sgn,   ///< −D·sgn(S_n): Lyapunov-consistent (default)
    Sat,   ///< −D·sat(S_n / S_scale): smoothed inside the boundary layer
    None,  ///< dropped: what the paper's figures look like
};
[[nodiscard]] std::string_view toString(MismatchTerm m);
[[nodiscard]] std::optional<MismatchTerm> mismatchFromString(std::string_view s);

inline constexpr int kFuzzySets = 7;

/// The one-input fuzzy system of SPEC §3 (Table 1): seven triangular sets A..G on z = S_n/S_scale.
struct FuzzyParams {
    /// Peaks p_j of the sets, strictly increasing; each triangle reaches its neighbours' peaks,
    /// the first and last are shoulders.
    std::array<double, kFuzzySets> peaks{-1.0, -0.667, -0.333, 0.0, 0.333, 0.667, 1.0};
    /// Output centres y_j ≥ 0 of the rules "if S_n is X then eta is X" (eta(S_n) ≥ 0 is what the
    /// Lyapunov argument needs).
    std::array<double, kFuzzySets> centres{1.0, 0.667, 0.333, 0.0, 0.333, 0.667, 1.0};
    /// Post-processing gain k1 > 0: eta(S_n) = k1 · Σ β_j y_j / Σ β_j.
    double k1 = 0.01;
};

/// LQR (control/Lqr.h): J = ∫ xᵀQx + R u² dt with Q = diag(q_1 .. q_2n).
struct LqrParams {
    std::array<double, kMaxStates> q{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};  ///< state weights q_j ≥ 0
    double r = 1.0;                                                            ///< input weight R > 0
};

/// Conventional SMC (control/ConventionalSmc.h): s = Σ a_i s_i, u's switching part K·sat(s/φ).
struct SmcParams {
    SubVec a{1.0, 1.0, 1.0, 1.0};  ///< surface weights; a_1 = 1 always (the normalisation), a_2.. non-zero
    double k = 1.0;                ///< switching gain K ≥ 0
    double phi = 0.1;              ///< boundary-layer width φ > 0
};

/// Super-twisting SMC (control/SuperTwisting.h) on the hierarchy's top surface S_n.
struct SuperTwistingParams {
    double k1 = 1.0;  ///< proportional gain on |S_n|^½ sgn(S_n), k1 ≥ 0
    double k2 = 1.0;  ///< integral gain: v' = k2 sgn(S_n), k2 ≥ 0
};

struct ControllerParams {
    int n = 2;                                        ///< subsystems
    SubVec c{};                                       ///< slopes c_i > 0 of s_i = c_i x_{2i−1} + x_{2i}, 1/s
    std::array<double, kMaxSubsystems - 1> lambda{};  ///< layer weights: S_i = lambda_{i−1} S_{i−1} + s_i
    double k = 0.0;                                   ///< reaching gain k ≥ 0, 1/s
    double eta = 0.0;                                 ///< switching gain eta ≥ 0 (HRSMC)
    SubVec dbar{};                                    ///< assumed mismatch bounds dbar_i ≥ 0
    MismatchTerm mismatch = MismatchTerm::Sgn;
    double sScale = 1.0;             ///< S_scale > 0: fuzzy input z = S_n / S_scale
    FuzzyParams fuzzy{};             ///< HRFSMC's switching gain
    LqrParams lqr{};                 ///< LQR's weights
    SmcParams smc{};                 ///< conventional SMC's surface and gains
    SuperTwistingParams twisting{};  ///< super-twisting's gains
    /// |Σ alpha_i b_i| below this is reported as a singular law instead of being divided by.
    double singularThreshold = 1e-6;
};

/// The first thing wrong with p, in words a user can act on; nullopt when p is usable.
[[nodiscard]] std::optional<std::string> validate(const ControllerParams& p);

/// Names of every scalar parameter for n subsystems: c1.., lambda1.., k, eta, dbar1.., k1,
/// s_scale, p1..p7 (fuzzy peaks), y1..y7 (fuzzy centres), then the baselines' lqr_q1..lqr_q2n,
/// lqr_r, smc_a2..smc_an, smc_k, smc_phi, st_k1, st_k2.
[[nodiscard]] std::vector<std::string> parameterNames(int n);
/// Whether the controller with this id reads the named parameter: HRSMC does not read the fuzzy
/// block (k1, s_scale, p1..p7, y1..y7), HRFSMC does not read the constant eta (its switching gain
/// is the fuzzy eta(S_n)); neither reads a baseline's lqr_/smc_/st_ names. LQR reads only lqr_*;
/// SMC reads c1.. and smc_*; super-twisting reads c1.., lambda1.. and st_*. An unknown controller
/// reads every name.
[[nodiscard]] bool controllerReads(std::string_view controllerId, std::string_view name);
/// Value of the named parameter; nullopt for an unknown name.
[[nodiscard]] std::optional<double> getParameter(const ControllerParams& p, std::string_view name);
/// Sets the named parameter when the result is valid; otherwise returns why and leaves p as it was.
[[nodiscard]] std::optional<std::string> setParameter(ControllerParams& p, std::string_view name, double value);
/// Sets several named parameters at once, validating only the result (two fuzzy peaks may move
/// past each other in one edit); otherwise returns why and leaves p as it was.
[[nodiscard]] std::optional<std::string> setParameters(ControllerParams& p,
                                                       const std::vector<std::pair<std::string, double>>& values);

}  // namespace hsmc::core
