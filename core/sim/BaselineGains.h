// SPDX-License-Identifier: MIT
#pragma once
// The baseline controllers' default gains for the plants that have them (help: method.md, section 9,
// where each number's reason is given): LQR's weights, conventional SMC's K and φ, super-twisting's
// gains. paperParams() puts them next to the paper's hierarchical gains, so every lane of a paper
// scenario can switch to a baseline and run. A plant without a row gets the
// parameter structs' generic defaults (control/ControllerParams.h).
#include "control/ControllerParams.h"

#include <string_view>

namespace hsmc::core {

struct BaselineGains {
    std::string_view plant;  ///< plant id
    LqrParams lqr;
    double smcK = 2.0;     ///< SMC's switching gain K (its surface weights come from the case's λ)
    double smcPhi = 0.05;  ///< SMC's boundary-layer width φ
    SuperTwistingParams twisting;
};

/// The row of a plant, or nullptr.
[[nodiscard]] const BaselineGains* baselineGains(std::string_view plantId);

}  // namespace hsmc::core
