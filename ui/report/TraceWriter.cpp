#include "TraceWriter.h"

#include "Preset.h"
#include "TraceExport.h"

#include <QDir>

namespace hsmc::report {

TraceWriter::TraceWriter(const QString& outDir) : outDir_(outDir) {}

bool TraceWriter::write(const CaseRun& run, const QString& relPath, const QString& title, QString* error) const
{
    const QString path = QDir(outDir_).filePath(relPath);
    // The trace CSV holds the lab's pair, HRSMC then HRFSMC, whichever lanes they run in.
    const auto hrsmc = core::findLane(run.scenario, "hrsmc");
    const auto hrfsmc = core::findLane(run.scenario, "hrfsmc");
    if (!hrsmc || !hrfsmc || *hrsmc >= run.lanes.size() || *hrfsmc >= run.lanes.size()) {
        if (error) *error = QString("cannot make the trace %1: the run has no HRSMC and HRFSMC lanes").arg(path);
        return false;
    }
    io::PresetInfo info;
    info.name = QString("hsmc-cli reproduce: %1").arg(title);
    QString why;
    const QByteArray csv = io::traceCsv(run.scenario, run.lanes[*hrsmc], run.lanes[*hrfsmc], &why, info);
    if (csv.isEmpty()) {
        if (error) *error = QString("cannot make the trace %1: %2").arg(path, why);
        return false;
    }
    if (!io::writeFileAtomically(path, csv, &why)) {
        if (error) *error = why.isEmpty() ? "cannot write " + path : why;
        return false;
    }
    return true;
}

}  // namespace hsmc::report
