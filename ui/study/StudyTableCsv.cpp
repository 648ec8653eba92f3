// SPDX-License-Identifier: MIT
#include "StudyTableCsv.h"

#include "StudyText.h"

#include "io/SafeFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>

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
    QByteArray out = "index";
    for (const std::string& name : core::variableNames(spec)) out += ',' + QByteArray::fromStdString(name);
    for (const core::Lane& lane : spec.base.lanes) {
        const QByteArray p = QByteArray::fromStdString(lane.controller) + '_';
        for (const char* col : {"status", "success"}) out += ',' + p + col;
        for (core::StudyMetric m : core::kStudyMetrics) {
            if (m == core::StudyMetric::Success) continue;
            if (m == core::StudyMetric::SettlingTime) out += ',' + p + "t_end";
            out += ',' + p + QByteArray(core::metricId(m).data(), static_cast<qsizetype>(core::metricId(m).size()));
        }
    }
    out += '\n';
    for (const core::CellResult& c : results) {
        out += QByteArray::number(static_cast<qulonglong>(c.index));
        for (double v : c.values) out += ',' + number(v);
        for (const core::LaneOutcome& o : c.lanes) {
            out += ',' + statusId(o.status).toUtf8();
            out += o.success ? ",1" : ",0";
            out += ',' + number(o.tEnd);
            for (core::StudyMetric m : core::kStudyMetrics)
                if (m != core::StudyMetric::Success) out += ',' + number(core::metricValue(o, m));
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
