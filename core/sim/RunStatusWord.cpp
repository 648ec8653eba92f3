// SPDX-License-Identifier: MIT
#include "sim/RunStatusWord.h"

#include <array>
#include <utility>

namespace hsmc::core {

namespace {
constexpr std::array<std::pair<RunStatus, std::string_view>, 6> kWords{{
    {RunStatus::Running, "finished"},
    {RunStatus::Diverged, "diverged"},
    {RunStatus::Fell, "fell"},
    {RunStatus::Singular, "singular"},
    {RunStatus::Refused, "refused"},
    {RunStatus::Cancelled, "cancelled"},
}};
}  // namespace

std::string_view statusWord(RunStatus s)
{
    for (const auto& [status, word] : kWords)
        if (status == s) return word;
    return "unknown";
}

std::optional<RunStatus> statusFromWord(std::string_view word)
{
    for (const auto& [status, w] : kWords)
        if (w == word) return status;
    return std::nullopt;
}

}  // namespace hsmc::core
