// SPDX-License-Identifier: MIT
#pragma once
// What a control law carries from one sample to the next: an integral (super-twisting's v, an
// integrator's ∫e dt), a filter's state, the last few inputs. It lives in the simulator's state,
// one per lane, never in the controller: a controller holds parameters only and is const while
// it runs, so reset is an assignment, a copy of the simulator's state copies the memory, and a
// replay from the same state is exact.
//
// A plain fixed array (no allocation, trivially copyable): the law reads it at sample k and
// leaves it as it must be at sample k + 1. Zero at reset. Each controller documents which
// entries it uses and declares how many (SlidingModeController::memorySize); HRSMC and HRFSMC
// use none. Memory on the plant's side (an actuator lag's output, delay lines) belongs to the
// lane's plant state next to x (sim/Simulator.h, LaneState), not here.
#include <array>

namespace hsmc::core {

/// Entries a controller may keep between samples.
inline constexpr int kControllerMemory = 8;

struct ControllerMemory {
    std::array<double, kControllerMemory> v{};  ///< units as the controller documents them
    friend bool operator==(const ControllerMemory&, const ControllerMemory&) = default;
};

}  // namespace hsmc::core
