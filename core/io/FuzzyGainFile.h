// SPDX-License-Identifier: MIT
#pragma once
// FuzzyGainFile: HRFSMC's fuzzy gain as the text of a MATLAB .fis or a fuzzylite .fll file and
// back — FuzzyGainExchange (what the file says) with FisFormat / FllFormat (how it says it).
// Qt-free; the lab's file dialogs and the CLI read and write the bytes (ui/io/FuzzyGainFiles).
#include "io/FuzzyGainExchange.h"

#include <optional>
#include <string>
#include <string_view>

namespace hsmc::core {

class FuzzyGainFile {
public:
    /// "fis" or "fll" (any case) → the format; nullopt otherwise.
    [[nodiscard]] static std::optional<FuzzyFileFormat> formatFromName(std::string_view name);
    /// The format a file name's suffix (.fis, .fll, any case) names; nullopt otherwise.
    [[nodiscard]] static std::optional<FuzzyFileFormat> formatFromPath(std::string_view path);
    /// The format text looks like: a first line "[System]" (.fis) or "Engine: …" (.fll).
    [[nodiscard]] static std::optional<FuzzyFileFormat> sniff(std::string_view text);
    [[nodiscard]] static std::string_view name(FuzzyFileFormat format);  ///< "fis" / "fll"

    /// The file for (fuzzy, sScale); nullopt with *error when validate() refuses the parameters.
    [[nodiscard]] static std::optional<std::string> write(const FuzzyParams& fuzzy, double sScale,
                                                          FuzzyFileFormat format, std::string* error = nullptr);
    /// The lab's parameters from a file's text, or the refusal with its line.
    [[nodiscard]] static FuzzyGainImport read(std::string_view text, FuzzyFileFormat format);
};

}  // namespace hsmc::core
