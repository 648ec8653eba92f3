// SPDX-License-Identifier: MIT
#pragma once
// The rows of a study's runs.csv (and of runs.partial.csv, which `hsmc-cli study` appends to as
// cells finish and reads back to resume): one row per cell — its index, each study variable's
// value, and per lane: status, success, t_end, settling_time, iae, peak_u, rms_u_last_s,
// chattering. Numbers in shortest round-trip text (std::to_chars), so a row read back gives the
// very doubles written and a resumed study writes the same bytes as an uninterrupted one.
#include "study/StudyRunner.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace hsmc::io {

class StudyRunsCsv {
public:
    /// The shortest text that reads back as v: "nan", "inf", "-inf" for non-finite values.
    [[nodiscard]] static std::string number(double v);
    /// The column prefix of each lane: its controller id, or "lane<i>" when two lanes share one.
    [[nodiscard]] static std::vector<std::string> lanePrefixes(const core::StudySpec& s);
    /// The header line (with its newline).
    [[nodiscard]] static QByteArray header(const core::StudySpec& s);
    /// One row (with its newline).
    [[nodiscard]] static QByteArray row(const core::StudySpec& s, const core::CellResult& cell);
    /// A row read back (no newline), or nullopt with *why set; values are recomputed from the spec.
    [[nodiscard]] static std::optional<core::CellResult> parse(const core::StudySpec& s, const QByteArray& line,
                                                               QString* why);
};

}  // namespace hsmc::io
