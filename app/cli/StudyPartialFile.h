// SPDX-License-Identifier: MIT
#pragma once
// DIR/runs.partial.csv: the cells of a study finished so far, appended and flushed one row per
// cell as they finish, so an interrupted `hsmc-cli study` loses nothing it computed and the same
// command resumes. Its first line carries the SHA-256 of the study's canonical JSON: the rows of
// another study are never mixed in. A last row cut short (the process killed mid-write) is dropped.
// Appended in place, not through SafeFile: a log that must keep every row written before an
// interruption is what a temporary file renamed at the end cannot be. The final files are SafeFile's.
#include "study/StudyRunner.h"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <map>
#include <optional>

namespace hsmc::app {

class StudyPartialFile {
public:
    /// The first line for a study of this hash (with its newline).
    [[nodiscard]] static QByteArray firstLine(const QByteArray& studyHash);

    /// Opens path for appending: reads the rows already there (checking the hash and the header),
    /// or starts the file. False with *error set (a different study: *differentStudy = true).
    bool open(const QString& path, const core::StudySpec& s, const QByteArray& studyHash, QString* error,
              bool* differentStudy);
    /// The cells read back, by index.
    [[nodiscard]] const std::map<std::size_t, core::CellResult>& done() const { return done_; }
    /// Appends one cell's row and flushes it to the system. False when the write failed.
    bool append(const core::CellResult& cell);
    [[nodiscard]] QString errorString() const { return file_.errorString(); }
    /// Closes and deletes the file (after the final files are written).
    bool remove();

private:
    const core::StudySpec* spec_ = nullptr;
    QFile file_;
    std::map<std::size_t, core::CellResult> done_;
};

}  // namespace hsmc::app
