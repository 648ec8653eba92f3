// SPDX-License-Identifier: MIT
#pragma once
// FuzzyGainFiles: HRFSMC's fuzzy gain to and from .fis / .fll files on disk (the text is
// core::FuzzyGainFile's). Shared by the lab's fuzzy editor and `hsmc-cli fuzzy`.
// - save: through QSaveFile with every write and the commit checked (writeFileAtomically): a
//   failed save leaves the old file as it was and says why, naming the path.
// - load: only a regular file of at most kMaxBytes is read — a folder, a FIFO or a device is
//   refused before opening, so nothing blocks and nothing grows memory; the format is the one
//   the text shows ([System] or Engine:), else the suffix's. A refusal names the path, the line
//   and what differs from the lab's structure. QtCore only; any thread.
#include "io/FuzzyGainFile.h"

#include <QString>

namespace hsmc::io {

class FuzzyGainFiles {
public:
    static constexpr qint64 kMaxBytes = 1 << 20;

    /// Writes the file; on failure false with *error set and the old file untouched.
    static bool save(const QString& path, const core::FuzzyParams& fuzzy, double sScale, core::FuzzyFileFormat format,
                     QString* error = nullptr);
    /// Reads the file; when refused, result.ok() is false and *error is "PATH: line N: why".
    [[nodiscard]] static core::FuzzyGainImport load(const QString& path, QString* error = nullptr);
    /// The format for a path's suffix, or nullopt (".fis", ".fll", any case).
    [[nodiscard]] static std::optional<core::FuzzyFileFormat> formatOf(const QString& path);
};

}  // namespace hsmc::io
