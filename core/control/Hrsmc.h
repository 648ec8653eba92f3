// SPDX-License-Identifier: MIT
#pragma once
// HRSMC: the hierarchical law with a constant switching gain eta (the help's method page).
#include "control/SlidingModeController.h"

namespace hsmc::core {

class Hrsmc final : public SlidingModeController {
public:
    using SlidingModeController::SlidingModeController;
    [[nodiscard]] std::string_view id() const override { return "hrsmc"; }
    [[nodiscard]] std::string_view displayName() const override { return "HRSMC"; }
    [[nodiscard]] double switchingGain(double) const override { return p_.eta; }
};

}  // namespace hsmc::core
