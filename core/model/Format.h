// SPDX-License-Identifier: MIT
#pragma once
// Small text helpers for messages and files. GCC 12 has no <format>, so numbers are written
// with std::to_chars, which gives the shortest text that reads back to the same double, and read
// with std::from_chars, which reads that text back exactly.
#include <charconv>
#include <cmath>
#include <optional>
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

/// A strict finite double, the inverse of num(): "1e-3", "-0.5", "+2"; nullopt for "", "1.0x",
/// "nan", "inf", " 1" (no surrounding space) and anything longer than 64 characters.
[[nodiscard]] inline std::optional<double> parseNumber(std::string_view text)
{
    if (text.empty() || text.size() > 64) return std::nullopt;
    // from_chars rejects a leading '+', which people type: accept it explicitly.
    if (text.front() == '+') {
        text.remove_prefix(1);
        // "+-1" is not one number: from_chars would take the '-' that follows.
        if (!text.empty() && (text.front() == '-' || text.front() == '+')) return std::nullopt;
    }
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace hsmc::core
