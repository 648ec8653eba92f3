// SPDX-License-Identifier: MIT
#include "StudySummaryFiles.h"

#include "QtText.h"

#include "StudyRunsCsv.h"

#include "JsonWriter.h"

#include "control/ControllerKind.h"

#include <QString>
#include <QStringList>

#include <cmath>

namespace hsmc::app {

namespace {

using io::qs;

QString laneName(const core::StudySpec& s, std::size_t l)
{
    return l < s.base.lanes.size() ? qs(core::controllerKind(s.base.lanes[l].controller).displayName)
                                   : QStringLiteral("lane %1").arg(l + 1);
}

QString differenceName(const core::StudySpec& s)
{
    return laneName(s, 1) + QStringLiteral(" − ") + laneName(s, 0);
}

// Numbers for people: 4 significant digits, "—" for none.
QString num(double v)
{
    return std::isfinite(v) ? QString::number(v, 'g', 4) : QStringLiteral("—");
}

QString pct(double v)
{
    return QString::number(100.0 * v, 'f', 1) + QStringLiteral(" %");
}

QString formText(const core::StudySpec& s)
{
    QStringList parts;
    if (s.form == core::StudyForm::Grid) {
        for (const auto& a : s.axes)
            parts << QStringLiteral("%1 from %2 to %3 in %4 points%5")
                         .arg(qs(a.name), num(a.lo), num(a.hi))
                         .arg(a.points)
                         .arg(a.spacing == core::Spacing::Log ? QStringLiteral(" (log)") : QString());
        return QStringLiteral("grid: ") + parts.join(QStringLiteral(" × "));
    }
    for (const auto& v : s.random)
        parts << (v.kind == core::DistributionKind::Uniform
                      ? QStringLiteral("%1 ~ U[%2, %3]").arg(qs(v.name), num(v.a), num(v.b))
                      : QStringLiteral("%1 ~ N(%2, %3²)").arg(qs(v.name), num(v.a), num(v.b)));
    return QStringLiteral("Monte-Carlo: %1 draws%2")
        .arg(s.runs)
        .arg(parts.isEmpty() ? QString() : QStringLiteral(" of ") + parts.join(QStringLiteral(", ")));
}

// The rows of the tables, shared by Markdown and HTML: a header and cells.
struct Table {
    QStringList header;
    std::vector<QStringList> rows;
};

Table successTable(const core::StudySpec& s, const core::StudySummary& sum)
{
    Table t{{QStringLiteral("controller"), QStringLiteral("successes"), QStringLiteral("rate"),
             QStringLiteral("Wilson 95 % interval")},
            {}};
    for (std::size_t l = 0; l < sum.success.size(); ++l) {
        const auto& r = sum.success[l];
        const double rate = r.n ? static_cast<double>(r.successes) / static_cast<double>(r.n) : NAN;
        t.rows.push_back({laneName(s, l), QStringLiteral("%1 / %2").arg(r.successes).arg(r.n),
                          std::isfinite(rate) ? pct(rate) : QStringLiteral("—"),
                          pct(r.wilson95.lo) + QStringLiteral(" – ") + pct(r.wilson95.hi)});
    }
    return t;
}

Table metricTable(const core::StudySpec& s, const core::MetricSummary& m)
{
    Table t{{QString(), QStringLiteral("n"), QStringLiteral("q05"), QStringLiteral("q25"), QStringLiteral("median"),
             QStringLiteral("q75"), QStringLiteral("q95")},
            {}};
    auto row = [&](const QString& name, const core::MetricSummary::PerLane& p) {
        t.rows.push_back({name, QString::number(p.n), num(p.q05), num(p.q25), num(p.median), num(p.q75), num(p.q95)});
    };
    for (std::size_t l = 0; l < m.lanes.size(); ++l) row(laneName(s, l), m.lanes[l]);
    if (m.lanes.size() >= 2) row(differenceName(s), m.difference);
    return t;
}

QString metricTitle(core::StudyMetric m)
{
    const QString unit = qs(core::metricUnit(m));
    return qs(core::metricLabel(m)) + (unit.isEmpty() ? QString() : QStringLiteral(" [") + unit + ']');
}

QString mcnemarText(const core::StudySpec& s, const core::StudySummary& sum)
{
    return QStringLiteral("McNemar's exact test, %1 vs %2: %3 cells only %1 succeeded in, %4 only %2; p = %5")
        .arg(laneName(s, 0), laneName(s, 1))
        .arg(sum.successTest.onlyA)
        .arg(sum.successTest.onlyB)
        .arg(num(sum.successTest.pValue));
}

QString wilcoxonText(const core::StudySpec& s, const core::MetricSummary& m)
{
    return QStringLiteral("Wilcoxon signed-rank test of %1: n = %2 pairs, W+ = %3, p = %4")
        .arg(differenceName(s))
        .arg(m.test.n)
        .arg(num(m.test.wPlus), num(m.test.pValue));
}

QString markdownTable(const Table& t)
{
    QString out = QStringLiteral("| ") + t.header.join(QStringLiteral(" | ")) + QStringLiteral(" |\n|");
    for (qsizetype i = 0; i < t.header.size(); ++i) out += i == 0 ? QStringLiteral("---|") : QStringLiteral("---:|");
    out += '\n';
    for (const auto& r : t.rows) out += QStringLiteral("| ") + r.join(QStringLiteral(" | ")) + QStringLiteral(" |\n");
    return out;
}

QString htmlTable(const Table& t)
{
    QString out = QStringLiteral("<table>\n<tr>");
    for (const auto& h : t.header) out += QStringLiteral("<th>") + h.toHtmlEscaped() + QStringLiteral("</th>");
    out += QStringLiteral("</tr>\n");
    for (const auto& r : t.rows) {
        out += QStringLiteral("<tr>");
        for (const auto& c : r) out += QStringLiteral("<td>") + c.toHtmlEscaped() + QStringLiteral("</td>");
        out += QStringLiteral("</tr>\n");
    }
    return out + QStringLiteral("</table>\n");
}

void writePerLane(io::JsonWriter& w, std::string_view key, const core::MetricSummary::PerLane& p)
{
    w.beginObject(key);
    w.rawField("n", std::to_string(p.n));
    w.field("q05", p.q05).field("q25", p.q25).field("median", p.median).field("q75", p.q75).field("q95", p.q95);
    w.endObject();
}

bool pairwise(const core::StudySummary& sum)
{
    return sum.success.size() >= 2;
}

}  // namespace

QByteArray StudySummaryFiles::json(const core::StudySpec& s, const core::StudySummary& sum)
{
    io::JsonWriter w;
    w.beginObject();
    w.field("study", qs(s.name));
    w.field("form", s.form == core::StudyForm::Grid ? "grid" : "monte_carlo");
    w.rawField("cells", std::to_string(sum.cells));
    w.field("settle_within", s.success.settleWithin);
    const auto prefixes = io::StudyRunsCsv::lanePrefixes(s);
    w.beginArray("success");
    for (std::size_t l = 0; l < sum.success.size(); ++l) {
        const auto& r = sum.success[l];
        w.beginObject();
        w.field("lane", qs(prefixes.at(l)));
        w.rawField("successes", std::to_string(r.successes)).rawField("n", std::to_string(r.n));
        w.field("wilson95_low", r.wilson95.lo).field("wilson95_high", r.wilson95.hi);
        w.endObject();
    }
    w.endArray();
    if (pairwise(sum)) {
        w.beginObject("mcnemar");
        w.rawField("only_first", std::to_string(sum.successTest.onlyA));
        w.rawField("only_second", std::to_string(sum.successTest.onlyB));
        w.field("p", sum.successTest.pValue);
        w.endObject();
    }
    w.beginArray("metrics");
    for (const auto& m : sum.metrics) {
        w.beginObject();
        w.field("metric", qs(core::metricId(m.metric)));
        w.field("unit", qs(core::metricUnit(m.metric)));
        w.beginObject("lanes");
        for (std::size_t l = 0; l < m.lanes.size(); ++l) writePerLane(w, prefixes.at(l), m.lanes[l]);
        w.endObject();
        if (pairwise(sum)) {
            writePerLane(w, "difference", m.difference);
            w.beginObject("wilcoxon");
            w.rawField("n", std::to_string(m.test.n));
            w.field("w_plus", m.test.wPlus).field("p", m.test.pValue);
            w.endObject();
        }
        w.endObject();
    }
    w.endArray();
    w.endObject();
    return w.finish();
}

QByteArray StudySummaryFiles::markdown(const core::StudySpec& s, const core::StudySummary& sum)
{
    QString out = QStringLiteral("# Robustness study: ") + qs(s.name.empty() ? "unnamed" : s.name) + "\n\n";
    if (!s.description.empty()) out += qs(s.description) + "\n\n";
    out += formText(s) + QStringLiteral("; %1 cells summarised.\n\n").arg(sum.cells);
    out += QStringLiteral(
               "## Success\n\nA run succeeds when it reaches its duration and every position settles "
               "within %1 s.\n\n")
               .arg(num(s.success.settleWithin));
    out += markdownTable(successTable(s, sum));
    if (pairwise(sum)) out += '\n' + mcnemarText(s, sum) + ".\n";
    for (const auto& m : sum.metrics) {
        out += "\n## " + metricTitle(m.metric) + "\n\n" + markdownTable(metricTable(s, m));
        if (pairwise(sum)) out += '\n' + wilcoxonText(s, m) + ".\n";
    }
    return out.toUtf8();
}

QByteArray StudySummaryFiles::html(const core::StudySpec& s, const core::StudySummary& sum)
{
    const QString title = QStringLiteral("Robustness study: ") + qs(s.name.empty() ? "unnamed" : s.name);
    QString out = QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>") +
                  title.toHtmlEscaped() +
                  QStringLiteral(
                      "</title>\n<style>body{font-family:sans-serif;max-width:60em;margin:2em auto}"
                      "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .6em}"
                      "td{text-align:right}td:first-child{text-align:left}</style>\n</head>\n<body>\n");
    out += QStringLiteral("<h1>") + title.toHtmlEscaped() + QStringLiteral("</h1>\n");
    if (!s.description.empty()) out += QStringLiteral("<p>") + qs(s.description).toHtmlEscaped() + "</p>\n";
    out += QStringLiteral("<p>") +
           (formText(s) + QStringLiteral("; %1 cells summarised.").arg(sum.cells)).toHtmlEscaped() + "</p>\n";
    out += QStringLiteral(
               "<h2>Success</h2>\n<p>A run succeeds when it reaches its duration and every position settles "
               "within %1 s.</p>\n")
               .arg(num(s.success.settleWithin));
    out += htmlTable(successTable(s, sum));
    if (pairwise(sum)) out += QStringLiteral("<p>") + mcnemarText(s, sum).toHtmlEscaped() + ".</p>\n";
    for (const auto& m : sum.metrics) {
        out +=
            QStringLiteral("<h2>") + metricTitle(m.metric).toHtmlEscaped() + "</h2>\n" + htmlTable(metricTable(s, m));
        if (pairwise(sum)) out += QStringLiteral("<p>") + wilcoxonText(s, m).toHtmlEscaped() + ".</p>\n";
    }
    out += QStringLiteral("</body>\n</html>\n");
    return out.toUtf8();
}

}  // namespace hsmc::app
