// SPDX-License-Identifier: MIT
#pragma once
// A run's status as the one word every table the lab writes uses (a study's runs.csv, the
// comparison's table and CSV, the Robustness window): "finished" (a run that reached its
// duration, which the simulator calls Running), "diverged", "fell", "singular", "refused",
// "cancelled". One list, so a file written by one part reads back in another.
#include "sim/Simulator.h"

#include <optional>
#include <string_view>

namespace hsmc::core {

/// The word of a status.
[[nodiscard]] std::string_view statusWord(RunStatus s);
/// The status of a word; nullopt for any other text.
[[nodiscard]] std::optional<RunStatus> statusFromWord(std::string_view word);

}  // namespace hsmc::core
