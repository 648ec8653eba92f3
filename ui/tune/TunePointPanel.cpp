// SPDX-License-Identifier: MIT
#include "TunePointPanel.h"

#include "TuneForm.h"

#include "control/ControllerParams.h"

#include <QLabel>
#include <QVBoxLayout>

namespace hsmc::ui {

namespace {
QString num(double v)
{
    return QString::number(v, 'g', 5);
}
}  // namespace

TunePointPanel::TunePointPanel(QWidget* parent) : QWidget(parent), label_(new QLabel)
{
    setObjectName(QStringLiteral("tunePoint"));
    label_->setTextFormat(Qt::RichText);
    label_->setWordWrap(true);
    label_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(label_, 1);
    clear();
}

void TunePointPanel::clear()
{
    label_->setText(tr("<i>Run a tuning: the best gains found show here, and Apply loads them into the lane.</i>"));
}

QString TunePointPanel::text() const
{
    return label_->text();
}

void TunePointPanel::show(const std::vector<std::string>& parameters, const core::TuneEvaluation& e,
                          const core::TuneSetup& setup, const QString& what)
{
    // "Before": a parameter's value in the first tuned lane whose controller reads it.
    const auto before = [&](const std::string& name) -> std::optional<double> {
        for (const std::size_t l : core::tunedLanes(setup))
            if (core::controllerReads(setup.base.lanes[l].controller, name))
                return core::getParameter(setup.base.lanes[l].params, name);
        return core::getParameter(setup.base.lanes[setup.lane].params, name);
    };
    QString html = tr("<b>Evaluation %1</b> (%2)").arg(e.index + 1).arg(what.toHtmlEscaped());
    html += QStringLiteral(
                "<table cellspacing='0' cellpadding='2'><tr><th align='left'>%1</th>"
                "<th align='right'>%2</th><th align='right'>%3</th></tr>")
                .arg(tr("parameter"), tr("tuned"), tr("before"));
    for (std::size_t i = 0; i < parameters.size() && i < e.values.size(); ++i) {
        const auto was = before(parameters[i]);
        html +=
            QStringLiteral("<tr><td>%1</td><td align='right'><b>%2</b></td><td align='right'>%3</td></tr>")
                .arg(QString::fromStdString(parameters[i]), num(e.values[i]), was ? num(*was) : QStringLiteral("–"));
    }
    html += QStringLiteral("</table><p>");
    html += tr("cost %1").arg(num(e.cost.cost));
    // Both controllers: the cost is the mean of the lanes' costs; show each.
    for (std::size_t l = 0; l < e.cost.lanes.size() && l < core::tunedLanes(setup).size(); ++l)
        html +=
            QStringLiteral("<br>&nbsp;&nbsp;%1")
                .arg(tr("%1 lane: %2")
                         .arg(QString::fromStdString(setup.base.lanes[core::tunedLanes(setup)[l]].controller).toUpper(),
                              num(e.cost.lanes[l].cost)));
    for (std::size_t t = 0; t < setup.cost.terms.size() && t < e.cost.metrics.size(); ++t)
        html += QStringLiteral("<br>%1: %2")
                    .arg(TuneForm::metricLabel(setup.cost.terms[t].metric).toHtmlEscaped(), num(e.cost.metrics[t]));
    const std::size_t draws = (setup.robust == 0 ? 1 : setup.robust) * core::tunedLanes(setup).size();
    if (e.cost.failures > 0)
        html += QStringLiteral("<br><span style='color:#b00020'>%1</span>")
                    .arg(tr("%1 of %2 runs fell or diverged").arg(e.cost.failures).arg(draws));
    html += QStringLiteral("</p>");
    label_->setText(html);
}

}  // namespace hsmc::ui
