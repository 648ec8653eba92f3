// SPDX-License-Identifier: MIT
#pragma once
// Traces as CSV, read back: readCsv parses what CsvWriter (io/CsvWriter.h, included here for
// the callers that do both) writes, or any numeric table with a header.
#include "io/CsvWriter.h"

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace hsmc::core {

/// A parsed CSV table of numbers (leading text columns are kept as text).
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;       ///< numeric columns only, in header order
    std::vector<std::vector<std::string>> text;  ///< text columns, per row (empty if none)
    std::vector<bool> isText;                    ///< per header column
};

/// Reads a table written by CsvWriter (or any comma-separated table with a header and numeric
/// cells; columns named in textColumns are kept as text). Lines starting with '#' are comments.
/// On error returns nullopt and sets error to "line L: what" — never throws, never crashes.
[[nodiscard]] std::optional<CsvTable> readCsv(std::istream& in, std::string& error,
                                              const std::vector<std::string>& textColumns = {},
                                              std::size_t maxRows = 50'000'000);

}  // namespace hsmc::core
