// SPDX-License-Identifier: MIT
#include "StudySummaryPanel.h"

#include "QtText.h"

#include "StudyText.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"

#include <QLabel>
#include <QVBoxLayout>

namespace hsmc::ui {

namespace {
QString pText(double p)
{
    return p < 0.001 ? QStringLiteral("p &lt; 0.001") : QStringLiteral("p = ") + QString::number(p, 'f', 3);
}
QString pct(double x)
{
    return QString::number(100.0 * x, 'f', 1) + QStringLiteral(" %");
}
}  // namespace

StudySummaryPanel::StudySummaryPanel(QWidget* parent) : QWidget(parent)
{
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    label_ = new QLabel;
    label_->setObjectName(QStringLiteral("studySummary"));
    label_->setTextFormat(Qt::RichText);
    label_->setWordWrap(true);
    label_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(label_);
    setToolTip(tr("Help ▸ Robustness studies explains these numbers"));
}

void StudySummaryPanel::setStudy(const core::StudySpec& spec)
{
    spec_ = spec;
    results_.clear();
    show();
}

void StudySummaryPanel::setMetric(core::StudyMetric metric)
{
    metric_ = metric;
    show();
}

void StudySummaryPanel::setResults(const std::vector<core::CellResult>& results)
{
    results_ = results;
    show();
}

QString StudySummaryPanel::text() const
{
    return label_->text();
}

void StudySummaryPanel::show()
{
    if (results_.empty() || spec_.base.lanes.size() < 2) {
        label_->setText(tr("<i>No runs yet.</i>"));
        return;
    }
    const core::StudySummary s = core::summarise(results_);
    QString html = QStringLiteral("<table cellspacing=0 cellpadding=3><tr><td></td>");
    for (std::size_t l = 0; l < 2; ++l)
        html += QStringLiteral("<th style='color:%1'>%2</th>")
                    .arg(palette::laneColour(laneKind(spec_.base, l)).name(), laneName(laneKind(spec_.base, l)));
    html += QStringLiteral("</tr><tr><td>%1</td>").arg(tr("success"));
    for (std::size_t l = 0; l < 2 && l < s.success.size(); ++l) {
        const auto& r = s.success[l];
        const double rate = r.n > 0 ? static_cast<double>(r.successes) / static_cast<double>(r.n) : 0.0;
        html += QStringLiteral("<td>%1 (%2/%3)<br><small>95 %: %4 … %5</small></td>")
                    .arg(pct(rate))
                    .arg(r.successes)
                    .arg(r.n)
                    .arg(pct(r.wilson95.lo), pct(r.wilson95.hi));
    }
    html += QStringLiteral("</tr>");
    const core::MetricSummary* m = nullptr;
    for (const core::MetricSummary& x : s.metrics)
        if (x.metric == metric_) m = &x;
    const QString label = io::qs(core::metricLabel(metric_));
    if (m && m->lanes.size() >= 2) {
        html += QStringLiteral("<tr><td>%1</td>").arg(tr("median %1").arg(label));
        for (std::size_t l = 0; l < 2; ++l)
            html += QStringLiteral("<td>%1 <small>(n = %2)</small></td>")
                        .arg(m->lanes[l].n > 0 ? metricText(metric_, m->lanes[l].median) : QStringLiteral("—"))
                        .arg(m->lanes[l].n);
        html += QStringLiteral("</tr>");
    }
    html += QStringLiteral("</table>");
    const QString a = laneName(laneKind(spec_.base, 0));
    const QString b = laneName(laneKind(spec_.base, 1));
    html += tr("<p>Only %1 succeeded: %2 cells, only %3: %4 — McNemar %5</p>")
                .arg(a)
                .arg(s.successTest.onlyA)
                .arg(b)
                .arg(s.successTest.onlyB)
                .arg(pText(s.successTest.pValue));
    if (m)
        html += tr("<p>Median %1 − %2 of %3: %4 over %5 pairs — Wilcoxon %6</p>")
                    .arg(b, a, label)
                    .arg(m->difference.n > 0 ? metricText(metric_, m->difference.median) : QStringLiteral("—"))
                    .arg(m->difference.n)
                    .arg(pText(m->test.pValue));
    else if (metric_ == core::StudyMetric::Success)
        html += tr("<p>Colour by another metric for its medians and Wilcoxon's test.</p>");
    label_->setText(html);
}

}  // namespace hsmc::ui
