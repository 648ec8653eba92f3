// SPDX-License-Identifier: MIT
#include "RobustnessMaps.h"

#include "StudyText.h"
#include "study/StudyMapPlot.h"

#include "widgets/LaneLabels.h"

#include <qwt_plot_canvas.h>

#include <QEvent>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QLabel>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>

namespace hsmc::ui {

RobustnessMaps::RobustnessMaps(QWidget* parent) : QWidget(parent)
{
    auto* h = new QHBoxLayout(this);
    h->setContentsMargins(0, 0, 0, 0);
    h->setSpacing(6);
    for (int i = 0; i < 3; ++i) {
        auto* column = new QVBoxLayout;
        titles_[i] = new QLabel;
        titles_[i]->setAlignment(Qt::AlignCenter);
        QFont f = titles_[i]->font();
        f.setBold(true);
        titles_[i]->setFont(f);
        maps_[i] = new StudyMapPlot;
        maps_[i]->setObjectName(QStringLiteral("studyMap%1").arg(i));
        maps_[i]->setMinimumSize(220, 200);
        maps_[i]->canvas()->installEventFilter(this);
        connect(maps_[i], &StudyMapPlot::cellClicked, this, &RobustnessMaps::cellClicked);
        column->addWidget(titles_[i]);
        column->addWidget(maps_[i], 1);
        h->addLayout(column, 1);
    }
}

void RobustnessMaps::setStudy(const core::StudySpec& spec, core::StudyMetric metric)
{
    spec_ = spec;
    results_.clear();
    const QString a = laneName(laneKind(spec.base, 0));
    const QString b = laneName(laneKind(spec.base, 1));
    titles_[0]->setText(a);
    titles_[1]->setText(b);
    titles_[2]->setText(tr("%1 − %2").arg(b, a));
    for (int i = 0; i < 3; ++i) {
        maps_[i]->setStudy(spec, i < 2 ? i : -1, metric);
        maps_[i]->setColourRange(std::nullopt);
    }
}

void RobustnessMaps::setMetric(core::StudyMetric metric)
{
    for (StudyMapPlot* m : maps_) m->setMetric(metric);
    shareRange();
}

void RobustnessMaps::addResults(const std::vector<core::CellResult>& cells)
{
    for (const core::CellResult& c : cells) results_[c.index] = c;
    for (StudyMapPlot* m : maps_) m->addResults(cells);
    shareRange();
}

void RobustnessMaps::clearResults()
{
    results_.clear();
    for (StudyMapPlot* m : maps_) {
        m->clearResults();
        m->setColourRange(std::nullopt);
    }
}

void RobustnessMaps::shareRange()
{
    // From the data of both lanes: unset first, so each map reports its own data's range.
    maps_[0]->setColourRange(std::nullopt);
    maps_[1]->setColourRange(std::nullopt);
    const auto r0 = maps_[0]->dataRange();
    const auto r1 = maps_[1]->dataRange();
    const std::pair<double, double> shared{std::min(r0.first, r1.first), std::max(r0.second, r1.second)};
    maps_[0]->setColourRange(shared);
    maps_[1]->setColourRange(shared);
}

QStringList RobustnessMaps::titles() const
{
    QStringList t;
    for (const QLabel* l : titles_) t << l->text();
    return t;
}

QString RobustnessMaps::cellText(std::size_t index) const
{
    const auto it = results_.find(index);
    if (it == results_.end()) return {};
    return cellToolTip(spec_, it->second);
}

bool RobustnessMaps::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        for (StudyMapPlot* m : maps_) {
            if (watched != m->canvas()) continue;
            auto* help = static_cast<QHelpEvent*>(event);
            const auto cell = m->cellAt(help->pos());
            const QString text = cell ? cellText(*cell) : QString();
            if (text.isEmpty())
                QToolTip::hideText();
            else
                QToolTip::showText(help->globalPos(), text, m->canvas());
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace hsmc::ui
