// SPDX-License-Identifier: MIT
#pragma once
// Why a run stopped, in words for people: the one place the simulator (sim/Simulator.cpp) and the
// batch kernel (batch/PackRunner.cpp), which stops its runs itself, take them from, so a run says
// the same whichever path computed it. Private to core.
#include "model/Types.h"
#include "plants/Plant.h"

#include <string>
#include <string_view>

namespace hsmc::core::detail {

/// "HRSMC diverged at t = … s: x2 = … (limit ±…)".
[[nodiscard]] std::string divergedText(std::string_view who, double t, int j, double value, double limit);
/// "HRSMC: the plant fell at t = … s: link 2 at … rad (…°) from upright, past ±… (angle_limit)".
[[nodiscard]] std::string fellText(std::string_view who, double t, const EnvelopeLimit& limit, const State& x,
                                   int states, double angleLimit, double trackLimit);
/// "HRSMC law is singular at t = … s: |Σ αᵢ bᵢ| = … is below … (change lambda or the plant)".
[[nodiscard]] std::string singularText(std::string_view who, double t, double denominator, double threshold);
/// "HRSMC produced a non-finite u at t = … s".
[[nodiscard]] std::string nonFiniteText(std::string_view who, double t);
/// A sample time without the round-off of t0 + j·Ts: "0.944", not "0.9440000000000001".
[[nodiscard]] std::string timeText(double t);

}  // namespace hsmc::core::detail
