// SPDX-License-Identifier: MIT
#pragma once
// Study files (core/study/StudySpec.h as JSON): read strictly, every field checked and a refused
// file naming the offending field; written through SafeFile. Examples: resources/studies/.
//
// Schema (version 1):
//   {
//     "schema": "hsmc-lab-study", "schema_version": 1,
//     "name": "…", "description": "…",                 (optional)
//     "base": "pendubot-paper-k1-0.01.json"              a built-in preset by file name, or a path
//                                                        relative to the study file, or
//     "base": { …a whole preset object… },
//     "duration": 5,                                     (optional: overrides the base's)
//     "grid": { "axes": [ {"name": "c1", "from": 4.5, "to": 7, "points": 16, "spacing": "linear"},
//                         {"name": "k",  "from": 1,   "to": 8, "points": 16} ] },
//   or
//     "monte_carlo": { "runs": 200,
//                      "vary": [ {"name": "err.m1", "distribution": "uniform", "low": -0.1, "high": 0.1},
//                                {"name": "x0.1", "distribution": "normal", "mean": 0.0, "sd": 0.05} ] },
//     "seed": 1, "seed_per_cell": true,                  (optional; defaults as StudySpec)
//     "success": { "settle_within": 5 },                 (optional)
//     "colour_by": "settling_time"                       (optional: the map's default metric id)
//   }
#include "study/StudyRunner.h"
#include "study/StudySpec.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>

namespace hsmc::io {

inline constexpr qint64 kMaxStudyBytes = 1 << 20;

struct StudyDocument {
    core::StudySpec spec;
    QString colourBy = QStringLiteral("settling_time");  ///< a core::metricId
};

struct StudyResult {
    std::optional<StudyDocument> study;  ///< set on success
    QString error;                       ///< otherwise why, naming the field
};

/// Parses study JSON; `baseDir` resolves a relative "base" path (empty: built-in presets only).
[[nodiscard]] StudyResult studyFromJson(const QByteArray& json, const QString& baseDir = {});
/// Reads a study file (a path or ":/studies/…"), bounded.
[[nodiscard]] StudyResult loadStudy(const QString& path);
/// The JSON text of a study (the base embedded as a preset object; stable key order).
[[nodiscard]] QByteArray studyToJson(const StudyDocument& doc);
bool saveStudy(const QString& path, const StudyDocument& doc, QString* error = nullptr);
/// The built-in studies (":/studies/….json").
[[nodiscard]] QStringList builtInStudies();

}  // namespace hsmc::io
