// SPDX-License-Identifier: MIT
#pragma once
// Fixed-size value types shared by every part of the core. SI units throughout.
#include <array>
#include <cstddef>

namespace hsmc::core {

/// Largest number of subsystems n of any plant the lab knows (the cart triple pendulum). Loops
/// run to the plant's n, never to this bound: the entries past n stay 0 and cost nothing.
inline constexpr int kMaxSubsystems = 4;
/// Largest state dimension 2n.
inline constexpr int kMaxStates = 2 * kMaxSubsystems;

/// Plant state x = [x1 .. x2n] in controller coordinates (SPEC §1): subsystem i owns
/// x_{2i-1} (a position: rad or m) and x_{2i} (its rate: rad/s or m/s). Entries past 2n are 0.
using State = std::array<double, kMaxStates>;
/// One value per subsystem (f_i, b_i, d_i, c_i, s_i, ...). Entries past n are 0.
using SubVec = std::array<double, kMaxSubsystems>;

/// x'_{2i} = f_i(x) + b_i(x) u + d_i(t) (SPEC eq. 1): the drift and input gain of each subsystem.
struct Dynamics {
    SubVec f{};  ///< drift acceleration f_i(x), rad/s² or m/s²
    SubVec b{};  ///< input gain b_i(x), (rad/s²)/(N·m) or (m/s²)/N
};

/// A point of a drawing, metres, x to the right and y up.
struct Point2 {
    double x = 0.0;
    double y = 0.0;
};

/// A point in space, metres: x to the right, y away from the viewer, z up (a plant that moves
/// in 3-D, such as the rotary pendulum, whose arm turns in the horizontal plane).
struct Point3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

}  // namespace hsmc::core
