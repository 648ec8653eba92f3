// SPDX-License-Identifier: MIT
#pragma once
// FuzzyText: what .fis and .fll files share at the level of text — their numbers and their lines.
// - number(v): the shortest text that reads back to v when v is a double ("0.667", "1e-05");
//   otherwise 21 significant digits, enough to read a long double back exactly; "inf", "-inf".
//   Both MATLAB and fuzzylite read lower-case inf (fuzzylite 6 does not read "Inf").
// - parse(text): a decimal number or ±inf (any case, a leading '+' allowed); nullopt for
//   anything else, NaN included. The long double is the text to about 20 digits, and converts
//   to exactly the double nearest the text (no double rounding).
// - lines(text): the lines without their end (LF or CR LF) and without a leading UTF-8 BOM.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

class FuzzyText {
public:
    [[nodiscard]] static std::string number(long double v);
    [[nodiscard]] static std::optional<long double> parse(std::string_view text);
    [[nodiscard]] static std::vector<std::string_view> lines(std::string_view text);
    /// text without leading and trailing blanks (spaces, tabs).
    [[nodiscard]] static std::string_view trim(std::string_view text);
    /// text split at runs of blanks (and commas when commas is true).
    [[nodiscard]] static std::vector<std::string_view> words(std::string_view text, bool commas = false);
};

}  // namespace hsmc::core
