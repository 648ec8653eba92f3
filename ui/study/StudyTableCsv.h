// SPDX-License-Identifier: MIT
#pragma once
// A study's results as a table of runs, one row per cell in index order, in the columns of
// hsmc-cli study's runs.csv: index, the study variables, then for each lane (prefixed with its
// controller id and a dot, "hrsmc.status"; "lane<i>" when two lanes share a controller) status, success, t_end,
// settling_time, iae, peak_u, rms_u_last_s, chattering. Numbers in their shortest round-trip text; NaN as "nan".
// The rows are io::StudyRunsCsv's, so the lab and the CLI write one format. Written through io::SafeFile.
#include "study/StudyRunner.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace hsmc::ui {

[[nodiscard]] QByteArray studyRunsCsv(const core::StudySpec& spec, std::vector<core::CellResult> results);
/// False with *error (naming the path, saying it was not saved) on failure; an old file stays.
bool writeStudyRunsCsv(const QString& path, const core::StudySpec& spec, const std::vector<core::CellResult>& results,
                       QString* error = nullptr);

}  // namespace hsmc::ui
