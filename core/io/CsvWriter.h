// SPDX-License-Identifier: MIT
#pragma once
// Traces as CSV (the help's conventions page): a header row, then one row per control sample,
//   t, x1..x2n, u, s1..sn, Sn, then S1..S(n−1), eta, u_eq, u_reach, u_switch, u_mismatch, d1..dn
// and, for a true plant that is not its model, u_applied, y1..y2n, d_eff, D after them (sim/Signals.h).
// Numbers use the shortest text that reads back to the same double.
#include "sim/Sample.h"

#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace hsmc::core {

class CsvWriter {
public:
    /// n = subsystems; leadingColumns are text columns written before the standard ones (e.g. "controller").
    /// truePlant: also the true plant's columns u_applied, y1..y2n, d_eff, D.
    explicit CsvWriter(std::ostream& out, int n, std::vector<std::string> leadingColumns = {}, bool truePlant = false);
    void writeHeader();
    /// One row; leading holds one text per leading column (e.g. the controller's name).
    void writeRow(const Sample& s, std::span<const std::string> leading = {});
    [[nodiscard]] static std::vector<std::string> columns(int n, bool truePlant = false);

private:
    std::ostream& out_;
    int n_;
    bool truePlant_ = false;
    std::vector<std::string> leading_;
    std::string line_;  // reused: no allocation per row once warm
};

}  // namespace hsmc::core
