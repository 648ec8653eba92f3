// SPDX-License-Identifier: MIT
#include "StudyText.h"

#include "QtText.h"

#include "sim/RunStatusWord.h"
#include "widgets/LaneLabels.h"

#include <QCoreApplication>

#include <cmath>
#include <exception>

namespace hsmc::ui {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("StudyText", s);
}
}  // namespace

QString variableTitle(const std::string& plantId, const std::string& name)
{
    std::optional<core::StudyVariableInfo> v;
    try {
        v = core::studyVariable(plantId, name);
    } catch (const std::exception&) {
        // an unknown plant: the bare name is all there is to say
    }
    if (!v) return QString::fromStdString(name);
    return v->unit.empty() ? io::qs(v->label) : QStringLiteral("%1 [%2]").arg(io::qs(v->label), io::qs(v->unit));
}

QString statusId(core::RunStatus status)
{
    return io::qs(core::statusWord(status));
}

QString metricText(core::StudyMetric metric, double value)
{
    if (metric == core::StudyMetric::Success) return value > 0.5 ? tr("yes") : tr("no");
    if (!std::isfinite(value)) return QStringLiteral("—");
    const QString unit = io::qs(core::metricUnit(metric));
    const QString number = QString::number(value, 'g', 4);
    return unit.isEmpty() ? number : QStringLiteral("%1 %2").arg(number, unit);
}

QString cellToolTip(const core::StudySpec& spec, const core::CellResult& cell)
{
    QString html = QStringLiteral("<b>%1</b><br>").arg(tr("Cell %1").arg(cell.index));
    const std::vector<std::string> names = core::variableNames(spec);
    for (std::size_t j = 0; j < names.size() && j < cell.values.size(); ++j)
        html +=
            QStringLiteral("%1 = %2<br>")
                .arg(variableTitle(spec.base.plant, names[j]).toHtmlEscaped(), QString::number(cell.values[j], 'g', 5));
    html += QStringLiteral("<table cellspacing=0 cellpadding=2><tr><td></td>");
    for (std::size_t l = 0; l < cell.lanes.size() && l < spec.base.lanes.size(); ++l)
        html += QStringLiteral("<th>%1</th>").arg(laneName(laneKind(spec.base, l)));
    html += QStringLiteral("</tr><tr><td>%1</td>").arg(tr("run"));
    for (const core::LaneOutcome& o : cell.lanes) html += QStringLiteral("<td>%1</td>").arg(statusId(o.status));
    html += QStringLiteral("</tr>");
    for (core::StudyMetric m : core::kStudyMetrics) {
        html += QStringLiteral("<tr><td>%1</td>").arg(io::qs(core::metricLabel(m)).toHtmlEscaped());
        for (const core::LaneOutcome& o : cell.lanes)
            html += QStringLiteral("<td align=right>%1</td>").arg(metricText(m, core::metricValue(o, m)));
        html += QStringLiteral("</tr>");
    }
    html += QStringLiteral("</table>");
    if (!cell.message.empty())
        html += QStringLiteral("<i>%1</i><br>").arg(QString::fromStdString(cell.message).toHtmlEscaped());
    html += tr("Click: load this scenario into the dashboard and run it");
    return html;
}

}  // namespace hsmc::ui
