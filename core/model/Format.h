// SPDX-License-Identifier: MIT
#pragma once
// Small text helpers for messages and files. GCC 12 has no <format>, so numbers are written
// with std::to_chars, which gives the shortest text that reads back to the same double.
#include <charconv>
#include <string>
#include <string_view>

namespace hsmc::core {

/// Shortest round-trip text of v ("0.1", "1e-05", "nan", "inf").
[[nodiscard]] inline std::string num(double v)
{
    char buf[32];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc{} ? std::string(buf, ptr) : std::string("?");
}
[[nodiscard]] inline std::string num(int v)
{
    return std::to_string(v);
}

}  // namespace hsmc::core
