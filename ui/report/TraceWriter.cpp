// SPDX-License-Identifier: MIT
#include "TraceWriter.h"

#include "TraceExport.h"

#include <QDir>

namespace hsmc::report {

TraceWriter::TraceWriter(const QString& outDir) : outDir_(outDir) {}

bool TraceWriter::write(const CaseRun& run, const QString& relPath, const QString& title, QString* error) const
{
    const QString path = QDir(outDir_).filePath(relPath);
    // The trace CSV holds the lab's pair: lanes 0 and 1, each row named by its lane's controller.
    if (run.lanes.size() < 2) {
        if (error) *error = QString("cannot make the trace %1: the run has fewer than two lanes").arg(path);
        return false;
    }
    io::PresetInfo info;
    info.name = QString("hsmc-cli reproduce: %1").arg(title);
    // Streamed to the file (through SafeFile), not built in memory first.
    QString why;
    if (!io::exportTraceCsv(path, run.scenario, run.lanes[0], run.lanes[1], &why, info)) {
        if (error) *error = why.isEmpty() ? "cannot write " + path : why;
        return false;
    }
    return true;
}

}  // namespace hsmc::report
