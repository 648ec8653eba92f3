// SPDX-License-Identifier: MIT
#include "StudyTableCsv.h"

#include "io/SafeFile.h"
#include "io/StudyRunsCsv.h"

#include <algorithm>

namespace hsmc::ui {

QByteArray studyRunsCsv(const core::StudySpec& spec, std::vector<core::CellResult> results)
{
    // The very rows `hsmc-cli study` writes (io::StudyRunsCsv), in index order.
    std::sort(results.begin(), results.end(),
              [](const core::CellResult& a, const core::CellResult& b) { return a.index < b.index; });
    QByteArray out = io::StudyRunsCsv::header(spec);
    for (const core::CellResult& c : results) out += io::StudyRunsCsv::row(spec, c);
    return out;
}

bool writeStudyRunsCsv(const QString& path, const core::StudySpec& spec, const std::vector<core::CellResult>& results,
                       QString* error)
{
    return io::writeFileAtomically(path, studyRunsCsv(spec, results), error);
}

}  // namespace hsmc::ui
