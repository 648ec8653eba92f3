// SPDX-License-Identifier: MIT
#pragma once
// Why a run stopped, in the words the scalar simulator uses (sim/Simulator.cpp): the batch kernel
// stops its runs itself and must say so exactly as a run on its own would. Private to core/batch;
// the batch tests compare the two paths' messages, so a change on one side shows.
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

}  // namespace hsmc::core::detail
