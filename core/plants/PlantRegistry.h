// SPDX-License-Identifier: MIT
#pragma once
// The plants the lab knows, as data: one row per plant (its id and its factory), in menu order.
// Adding a plant is its own files plus one row in PlantRegistry.cpp; nothing else in the lab
// branches on a plant's id (the GUI, presets and the command line learn a plant from what it
// declares through the Plant interface).
#include "plants/Plant.h"

#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace hsmc::core {

struct PlantEntry {
    std::string_view id;  ///< the plant's id(), e.g. "pendubot"
    /// Makes the plant with its nominal parameters overridden by name -> value; throws
    /// std::invalid_argument naming the plant or the parameter when one is wrong.
    std::shared_ptr<const Plant> (*make)(const std::map<std::string, double>& overrides);
};

/// Every plant, in menu order.
[[nodiscard]] std::span<const PlantEntry> plantRegistry();

}  // namespace hsmc::core
