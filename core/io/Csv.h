// SPDX-License-Identifier: MIT
#pragma once
// Traces as CSV (SPEC §6, foundation issue): a header row, then one row per control sample,
//   t, x1..x2n, u, s1..sn, Sn, then S1..S(n−1), eta, u_eq, u_reach, u_switch, u_mismatch, d1..dn
// Numbers use the shortest text that reads back to the same double.
#include "sim/Sample.h"

#include <istream>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace hsmc::core {

class CsvWriter {
public:
    /// n = subsystems; leadingColumns are text columns written before the standard ones (e.g. "controller").
    explicit CsvWriter(std::ostream& out, int n, std::vector<std::string> leadingColumns = {});
    void writeHeader();
    /// One row; leading holds one text per leading column (e.g. the controller's name).
    void writeRow(const Sample& s, std::span<const std::string> leading = {});
    [[nodiscard]] static std::vector<std::string> columns(int n);

private:
    std::ostream& out_;
    int n_;
    std::vector<std::string> leading_;
    std::string line_;  // reused: no allocation per row once warm
};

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
