// SPDX-License-Identifier: MIT
#pragma once
// The files a finished study leaves in its folder — runs.csv, summary.json / .md / .html, the maps
// (grid) or histograms (Monte-Carlo) as PNG and SVG, and study.json — made from the cells' results
// alone. One writer for `hsmc-cli study STUDY --out DIR` and for `hsmc-cli study merge`, so a study
// merged from shards is byte for byte the study run on one machine.
#include "StudyFile.h"

#include "study/StudyRunner.h"
#include "study/StudyStats.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace hsmc::app {

class StudyFinalFiles {
public:
    struct Output {
        QString name;
        QByteArray bytes;
    };
    /// The files in the order they are written; results sorted by cell index, every cell once.
    [[nodiscard]] static std::vector<Output> make(const io::StudyDocument& doc, const QByteArray& canonical,
                                                  const std::vector<core::CellResult>& results,
                                                  core::StudyMetric metric);
    /// Writes them into dir, each through SafeFile. False with *error set on the first failure.
    static bool write(const io::StudyDocument& doc, const QByteArray& canonical,
                      const std::vector<core::CellResult>& results, core::StudyMetric metric, const QString& dir,
                      QString* error);
    /// The lines printed once a study is written: its cell count and each controller's success rate.
    [[nodiscard]] static QString report(const io::StudyDocument& doc, const std::vector<core::CellResult>& results,
                                        const QString& dir);
    /// Whether dir holds no study.json or this study's (canonical JSON): a folder holding another
    /// study's results is never written into. False with *error naming the folder.
    [[nodiscard]] static bool folderIsFree(const QString& dir, const QByteArray& canonical, QString* error);
};

}  // namespace hsmc::app
