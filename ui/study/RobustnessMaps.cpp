// SPDX-License-Identifier: MIT
#include "RobustnessMaps.h"

#include "StudyText.h"
#include "study/StudyMapPlot.h"

#include <qwt_plot_canvas.h>

#include <QEvent>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QLabel>
#include <QToolTip>

#include <algorithm>
#include <cmath>
#include <optional>

namespace hsmc::ui {

RobustnessMaps::RobustnessMaps(QWidget* parent) : QWidget(parent)
{
    auto* h = new QHBoxLayout(this);
    h->setContentsMargins(0, 0, 0, 0);
    h->setSpacing(6);
    placeholder_ =
        new QLabel(tr("Choose what to vary and press Run study: the maps of both controllers and their "
                      "difference fill in here, coarse first."));
    placeholder_->setAlignment(Qt::AlignCenter);
    placeholder_->setWordWrap(true);
    h->addWidget(placeholder_, 1);
}

void RobustnessMaps::setStudy(const core::StudySpec& spec, core::StudyMetric metric)
{
    spec_ = spec;
    metric_ = metric;
    haveStudy_ = true;
    results_.clear();
    delete placeholder_;
    placeholder_ = nullptr;
    for (int i = 0; i < 3; ++i) {
        if (!maps_[i]) {
            maps_[i] = new StudyMapPlot;  // titled by the plot itself: the lane's name, or "B − A"
            maps_[i]->setObjectName(QStringLiteral("studyMap%1").arg(i));
            maps_[i]->setMinimumSize(220, 200);
            // A map has no grid to lay out or repaint before its first study: shown only after it.
            maps_[i]->setStudy(spec, i < 2 ? i : -1, metric);
            maps_[i]->canvas()->installEventFilter(this);
            connect(maps_[i], &StudyMapPlot::cellClicked, this, &RobustnessMaps::cellClicked);
            layout()->addWidget(maps_[i]);
            static_cast<QHBoxLayout*>(layout())->setStretchFactor(maps_[i], 1);
        }
        maps_[i]->setStudy(spec, i < 2 ? i : -1, metric);
        maps_[i]->setColourRange(std::nullopt);
    }
}

void RobustnessMaps::setMetric(core::StudyMetric metric)
{
    metric_ = metric;
    if (!haveStudy_) return;  // a map has no grid to recolour before its first study
    for (StudyMapPlot* m : maps_) m->setMetric(metric);
    shareRange();
}

void RobustnessMaps::addResults(const std::vector<core::CellResult>& cells)
{
    if (!haveStudy_) return;
    for (const core::CellResult& c : cells) results_[c.index] = c;
    std::vector<core::CellResult> shown = cells;
    fillGaps(shown);
    for (StudyMapPlot* m : maps_) m->addResults(shown);
    shareRange();  // repaints both lane maps now
    // The difference map with them, rather than up to a frame later: the batches themselves come
    // at most at the frame rate (StudyJob), so this is still one repaint per batch.
    maps_[2]->refreshNow();
}

void RobustnessMaps::fillGaps(std::vector<core::CellResult>& shown) const
{
    // The cells come coarse to fine (core::coarseToFine): those on the subgrid of stride 2^m
    // first. Until its own result comes, a cell shows the one at the corner of its 2^m block
    // (the finest stride whose corner has run), so the first cells give a whole coarse picture
    // that sharpens, rather than scattered dots. Tool tips and the table know only real results.
    if (spec_.form != core::StudyForm::Grid || spec_.axes.empty()) return;
    const std::size_t nx = static_cast<std::size_t>(spec_.axes[0].points);
    const std::size_t ny = spec_.axes.size() > 1 ? static_cast<std::size_t>(spec_.axes[1].points) : 1;
    if (nx * ny > kMaxFilledCells || results_.size() == nx * ny) return;
    for (std::size_t iy = 0; iy < ny; ++iy)
        for (std::size_t ix = 0; ix < nx; ++ix) {
            const std::size_t index = iy * nx + ix;
            if (results_.count(index)) continue;
            for (std::size_t stride = 2; stride < 2 * std::max(nx, ny); stride *= 2) {
                const auto corner = results_.find((iy - iy % stride) * nx + (ix - ix % stride));
                if (corner == results_.end()) continue;
                core::CellResult stand = corner->second;
                stand.index = index;
                shown.push_back(std::move(stand));
                break;
            }
        }
}

void RobustnessMaps::clearResults()
{
    results_.clear();
    if (!haveStudy_) return;
    for (StudyMapPlot* m : maps_) {
        m->clearResults();
        m->setColourRange(std::nullopt);
    }
}

void RobustnessMaps::shareRange()
{
    // Success has its fixed 0 … 1 scale; any other metric: one range over both lanes' values.
    std::optional<std::pair<double, double>> range;
    if (metric_ != core::StudyMetric::Success) {
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& [index, cell] : results_)
            for (std::size_t l = 0; l < 2 && l < cell.lanes.size(); ++l) {
                const double v = core::metricValue(cell.lanes[l], metric_);
                if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
            }
        if (lo <= hi) range = std::pair{lo, hi};
    }
    maps_[0]->setColourRange(range);
    maps_[1]->setColourRange(range);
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
            if (!m || watched != m->canvas()) continue;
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
