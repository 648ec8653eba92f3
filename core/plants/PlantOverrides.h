// SPDX-License-Identifier: MIT
#pragma once
// Applying name -> value overrides to a plant's parameter struct, the same way for every plant:
// each plant's factory lists its field names once, and an unknown name or a value that is not a
// finite number > 0 is refused with a message naming the plant and the parameter.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hsmc::core {

template <typename Params>
void applyOverrides(Params& p, std::string_view plant, const std::map<std::string, double>& overrides,
                    const std::vector<std::pair<std::string, double Params::*>>& fields)
{
    for (const auto& entry : overrides) {
        // Not a structured binding: clang 14 cannot capture one in a lambda.
        const std::string& name = entry.first;
        const double value = entry.second;
        auto it = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == name; });
        if (it == fields.end())
            throw std::invalid_argument("unknown parameter '" + name + "' for plant " + std::string(plant));
        if (!std::isfinite(value) || value <= 0.0)
            throw std::invalid_argument("plant parameter '" + name + "' must be a finite number > 0");
        p.*(it->second) = value;
    }
}

}  // namespace hsmc::core
