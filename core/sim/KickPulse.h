// SPDX-License-Identifier: MIT
#pragma once
// Kicks (sim/EventLog.h: @<k> kick joint=<j> size=<value> duration=<seconds>): a generalised force
// pulse Q — size N·m as a torque on a joint, or size N as a force on the cart — along position
// coordinate x_{2j+1} of every lane's true plant. It enters the dynamics as the input does, through
// the mass matrix: x'' gains M(x)⁻¹ Q (Plant::forcedAcceleration), so a torque on the Pendubot's
// link 2 changes both links' accelerations; it is not one of the mismatch terms d_i.
//
// Timing: the pulse starts and stops at sample boundaries. A kick stamped with sample k acts over
// the integration of samples k, k+1, …, k+N−1 with N = round(duration / Ts) at the Ts in force
// when it is applied (N ≥ 1; a change of Ts during the pulse keeps its N samples), so within a
// sample the force is constant and every integrator keeps its order; the impulse it delivers is
// size·N·Ts (size·duration when duration is a whole number of samples, e.g. 50 ms at 1 ms).
// Sample k itself still shows x(t_k) before the push: the first row it changes is k+1.
#include "plants/Plant.h"
#include "sim/EventLog.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsmc::core {

/// The longest kick, s: longer than that is a steady force, not a pulse.
inline constexpr double kMaxKickDuration = 10.0;

/// A kick in progress: part of the simulator's state (reset clears it; a replay of the event log
/// rebuilds it at the same sample).
struct KickPulse {
    int joint = 0;          ///< generalised coordinate (0-based): Q_joint = size
    double size = 0.0;      ///< N·m on a joint, N on the cart
    std::uint64_t end = 0;  ///< the first sample it no longer acts on
    friend bool operator==(const KickPulse&, const KickPulse&) = default;
};

/// Why kick event e cannot be applied to plant at sample period ts (naming the event), or nullopt:
/// a joint the plant does not have, a non-finite size, a duration that is not finite, ≤ 0, longer
/// than kMaxKickDuration or shorter than half a sample.
[[nodiscard]] std::optional<std::string> checkKick(const Event& e, const Plant& plant, double ts);
/// The pulse kick e (checked) starts at its sample, lasting round(duration / ts) samples.
[[nodiscard]] KickPulse startKick(const Event& e, double ts);
/// Drops the pulses that have ended before sample k and sums the rest into Q (zero first).
/// Returns whether any acts on sample k.
bool kickForce(std::vector<KickPulse>& pulses, std::uint64_t k, SubVec& Q);
/// Adds the accelerations M(x)⁻¹ Q of generalised forces Q to dxdt (a plant derivative at x).
void addGeneralisedForce(const Plant& plant, const SubVec& Q, const State& x, State& dxdt);
/// Where and how hard, for people: "joint 2: 0.5 N·m for 0.05 s", "the cart: −5 N for 0.05 s".
[[nodiscard]] std::string kickText(const Event& e, const Plant& plant);
/// A kick in words, for a mark on a plot: "kick on joint 2: 0.5 N·m for 0.05 s",
/// "kick on the cart: −5 N for 0.05 s".
[[nodiscard]] std::string describeKick(const Event& e, const Plant& plant);

}  // namespace hsmc::core
