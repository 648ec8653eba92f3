// SPDX-License-Identifier: MIT
#pragma once
// A side-by-side run as one CSV file (format in resources/presets/README.md, "Trace CSV"):
//
//   # comment lines: what the file is, then the preset that produced the run, one JSON line
//   # per comment line between "# --- preset ---" and "# --- end preset ---"
//   controller,t,x1,…,x2n,u,s1,…,sn,Sn,S1,…,S(n−1),eta,u_eq,u_reach,u_switch,u_mismatch,d1,…,dn
//   HRSMC,0,…
//   HRFSMC,0,…
//
// The columns after `controller` are core::CsvWriter's, numbers in shortest round-trip form, so
// core::readCsv(…, {"controller"}) reads back the exact doubles; pandas.read_csv(path,
// comment="#") and MATLAB readtable(path, "CommentStyle", "#") read it as a table. Rows
// alternate lane 0, lane 1 per control sample (the order a live run produces them); the
// controller column holds each lane's controller name (core/control/ControllerKind.h).
// Files are written through SafeFile: an export that fails leaves any old file untouched.
//
// Writing: TraceCsvWriter.h (included here). Reading the preset back from the comments: below.
#include "Preset.h"
#include "TraceCsvWriter.h"

#include <QByteArray>
#include <QString>

namespace hsmc::io {

/// The preset written into the comments of a trace CSV, validated like any preset.
[[nodiscard]] PresetResult presetFromCsvComments(const QString& path);
/// The same, from the CSV text.
[[nodiscard]] PresetResult presetFromCsvText(const QByteArray& csv);

}  // namespace hsmc::io
