// SPDX-License-Identifier: MIT
#pragma once
// HRFSMC: the hierarchical law whose switching gain is the fuzzy eta(S_n) (FuzzyGain).
#include "control/SlidingModeController.h"

namespace hsmc::core {

class Hrfsmc final : public SlidingModeController {
public:
    using SlidingModeController::SlidingModeController;
    [[nodiscard]] std::string_view id() const override { return "hrfsmc"; }
    [[nodiscard]] std::string_view displayName() const override { return "HRFSMC"; }
    [[nodiscard]] double switchingGain(double Sn) const override;
};

}  // namespace hsmc::core
