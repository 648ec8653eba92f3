// SPDX-License-Identifier: MIT
#pragma once
// The signals a sample carries, as data: what a plot row can show, what a CSV column holds.
// A plant with n subsystems has, in this order (the order of the CSV columns after t):
//   x1..x2n, u, s1..sn, Sn, S1..S(n−1), eta, u_eq, u_reach, u_switch, u_mismatch, d1..dn
// With a true plant that is not its model (sim/TruePlant.h) these follow:
//   u_applied, y1..y2n, d_eff, D
// (the input the plant received; the state the controller saw; what the model misses, weighted
// as S_n weighs it, and the bound D the law assumes for it).
// Plots, the CSV writer and the signal chooser read this catalogue; none keeps its own list.
#include "plants/Plant.h"
#include "sim/Sample.h"

#include <string>
#include <vector>

namespace hsmc::core {

enum class SignalKind {
    StateEntry,         ///< x_{index+1}
    Input,              ///< u
    Surface,            ///< s_{index+1}
    TopSurface,         ///< S_n
    Layer,              ///< S_{index+1}, index < n − 1
    Eta,                ///< the switching gain applied (HRFSMC: eta(S_n))
    UEquivalent,        ///< u's equivalent part
    UReaching,          ///< u's reaching part −k S_n / Σαb
    USwitching,         ///< u's switching part −eta sgn(S_n) / Σαb
    UMismatch,          ///< u's mismatch part −D m(S_n) / Σαb
    Disturbance,        ///< d_{index+1}
    AppliedInput,       ///< the u the plant received (after saturation, delay, lag)
    SeenState,          ///< y_{index+1}: x_{index+1} as the controller saw it
    EffectiveMismatch,  ///< Σ α_i (x'_{2i} − f_i − b_i u): what the nominal model misses
    LumpedBound,        ///< D = Σ |α_i| dbar_i, the bound the law assumes for it
};

struct SignalInfo {
    std::string id;     ///< stable key: "x1", "u", "s1", "Sn", "S1", "eta", "u_eq", "d1" (presets, CSV)
    std::string label;  ///< for people, e.g. "x1 = q1 − π/2 (link 1 from upright)"
    std::string unit;   ///< SI unit ("rad", "rad/s", "m", "N·m", "N", "rad/s²", …)
    std::string group;  ///< "state", "input", "surface", "gain", "disturbance"
    SignalKind kind = SignalKind::StateEntry;
    int index = 0;
};

/// Every signal of a sample of this plant, in the order above; with truePlant, also the signals
/// of the true plant (u_applied, y1..y2n, d_eff, D) after them.
[[nodiscard]] std::vector<SignalInfo> signalCatalog(const Plant& plant, bool truePlant = false);
/// What the lab's plots record, and so what a preset's "plots" may name: the catalogue with the
/// true plant's u_applied, d_eff and D always (an ideal plant's are u, Σα d and the bound, and an
/// Ideal → Realistic switch may come mid-run); what the controller saw, y, only with truePlant.
[[nodiscard]] std::vector<SignalInfo> plotSignals(const Plant& plant, bool truePlant);
/// The value of a signal in a sample.
[[nodiscard]] double signalValue(const Sample& s, SignalKind kind, int index);
[[nodiscard]] inline double signalValue(const Sample& s, const SignalInfo& info)
{
    return signalValue(s, info.kind, info.index);
}
/// The position of id in catalog, or −1.
[[nodiscard]] int findSignal(const std::vector<SignalInfo>& catalog, std::string_view id);

}  // namespace hsmc::core
