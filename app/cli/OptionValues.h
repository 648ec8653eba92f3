// SPDX-License-Identifier: MIT
#pragma once
// OptionValues: strict readers for hsmc-cli's option values. QString::toInt and friends accept
// surrounding spaces (" 5 " is 5) while the number options refuse them (core::parseNumber), so
// every integer goes through here too: digits only, the whole text, no sign where none makes
// sense. Each returns nullopt for anything else; the caller names the option.
#include <QString>

#include <cstdint>
#include <optional>

namespace hsmc::app {

class OptionValues {
public:
    /// A finite decimal number ("1e-3", "-0.5"); not " 1", "nan", "inf", "0x1p3".
    [[nodiscard]] static std::optional<double> number(const QString& text);
    /// A whole number 0 … 2^64 − 1 written as digits only.
    [[nodiscard]] static std::optional<std::uint64_t> unsignedWhole(const QString& text);
    /// A whole number from lo to hi (digits, an optional leading '-' when lo < 0).
    [[nodiscard]] static std::optional<long long> whole(const QString& text, long long lo, long long hi);
    /// A byte count: digits with an optional binary suffix K, M, G or T ("512M" = 512·2^20).
    [[nodiscard]] static std::optional<std::int64_t> bytes(const QString& text);
};

}  // namespace hsmc::app
