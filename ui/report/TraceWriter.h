// SPDX-License-Identifier: MIT
#pragma once
// Writes a case's trace as the lab's trace CSV (ui/io TraceExport: the preset that replays it in
// the comments, then one row per control sample and lane), through SafeFile.
//
// Threads: QtCore only and no shared state, so a reproduction calls it from its worker thread.
#include "CaseRun.h"

#include <QString>

namespace hsmc::report {

class TraceWriter {
public:
    /// Files go under outDir.
    explicit TraceWriter(const QString& outDir);

    /// Writes run's trace to outDir/relPath, named `title` in its comments. On failure returns
    /// false and sets *error to a sentence naming the file; an old file there is left as it was.
    bool write(const CaseRun& run, const QString& relPath, const QString& title, QString* error) const;

private:
    QString outDir_;
};

}  // namespace hsmc::report
