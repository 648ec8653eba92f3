// SPDX-License-Identifier: MIT
#pragma once
// Strict parsers for the command line's list arguments (--x0 a,b,… and --gains name=value,…).
// Every number must be a whole, finite decimal token; errors say which item and why.
#include "model/Format.h"  // parseNumber: the strict number every list item is

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hsmc::core {

/// "0.1,0.1,-0.1" → {0.1, 0.1, −0.1}; on error nullopt and error set.
[[nodiscard]] std::optional<std::vector<double>> parseNumberList(std::string_view text, std::string& error);

/// "c1=5.8,k=3.7" → {{"c1", 5.8}, {"k", 3.7}} in order; names are [A-Za-z_][A-Za-z0-9_]*.
[[nodiscard]] std::optional<std::vector<std::pair<std::string, double>>> parseAssignments(std::string_view text,
                                                                                          std::string& error);

}  // namespace hsmc::core
