// SPDX-License-Identifier: MIT
#pragma once
// The controllers a lane can hold, in one place: each one's id (presets, the command line), its
// name for people and its colour (plots, animation, figures — the same everywhere).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace hsmc::core {

struct ControllerKind {
    std::string_view id;           ///< "hrsmc", "hrfsmc", "lqr", "smc", "super-twisting"
    std::string_view displayName;  ///< "HRSMC", "HRFSMC", "LQR", "SMC", "Super-twisting"
    std::uint32_t rgb;             ///< 0xRRGGBB
    std::string_view summary;      ///< one line for a tooltip or --help
};

/// Every controller the lab knows, in menu order.
[[nodiscard]] std::span<const ControllerKind> controllerKinds();
/// The kind with this id, or nullptr.
[[nodiscard]] const ControllerKind* findControllerKind(std::string_view id);
/// The kind with this id; throws std::invalid_argument listing the known ids.
[[nodiscard]] const ControllerKind& controllerKind(std::string_view id);
/// "hrsmc, hrfsmc, lqr, smc, super-twisting": the known ids, for messages.
[[nodiscard]] std::string controllerIdList();

}  // namespace hsmc::core
