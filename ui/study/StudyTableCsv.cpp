// SPDX-License-Identifier: MIT
#include "StudyTableCsv.h"

#include "StudyText.h"

#include "io/SafeFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <string>

namespace hsmc::ui {

namespace {
QByteArray number(double v)
{
    if (std::isnan(v)) return QByteArrayLiteral("nan");
    if (std::isinf(v)) return v > 0 ? QByteArrayLiteral("inf") : QByteArrayLiteral("-inf");
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
    return QByteArray(buf, static_cast<qsizetype>(r.ptr - buf));
}
}  // namespace

QByteArray studyRunsCsv(const core::StudySpec& spec, std::vector<core::CellResult> results)
{
    std::sort(results.begin(), results.end(),
              [](const core::CellResult& a, const core::CellResult& b) { return a.index < b.index; });
    // A lane's columns are prefixed with its controller id, or "lane<i>" when two lanes share one.
    std::vector<QByteArray> prefixes;
    std::set<std::string> seen;
    bool shared = false;
    for (const core::Lane& lane : spec.base.lanes) {
        shared = shared || !seen.insert(lane.controller).second;
        prefixes.push_back(QByteArray::fromStdString(lane.controller));
    }
    if (shared)
        for (std::size_t i = 0; i < prefixes.size(); ++i) prefixes[i] = "lane" + QByteArray::number(i + 1);
    QByteArray out = "index";
    for (const std::string& name : core::variableNames(spec)) out += ',' + QByteArray::fromStdString(name);
    for (const QByteArray& p : prefixes)
        for (const char* col :
             {"status", "success", "t_end", "settling_time", "iae", "peak_u", "rms_u_last_s", "chattering"})
            out += ',' + p + '.' + col;
    out += '\n';
    for (const core::CellResult& c : results) {
        out += QByteArray::number(static_cast<qulonglong>(c.index));
        for (double v : c.values) out += ',' + number(v);
        for (const core::LaneOutcome& o : c.lanes) {
            out += ',' + statusId(o.status).toUtf8();
            out += o.success ? ",1" : ",0";
            for (double v : {o.tEnd, o.settlingTime, o.iae, o.peakAbsU, o.rmsULastSecond, o.chatteringIndex})
                out += ',' + number(v);
        }
        out += '\n';
    }
    return out;
}

bool writeStudyRunsCsv(const QString& path, const core::StudySpec& spec, const std::vector<core::CellResult>& results,
                       QString* error)
{
    return io::writeFileAtomically(path, studyRunsCsv(spec, results), error);
}

}  // namespace hsmc::ui
