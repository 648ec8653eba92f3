// SPDX-License-Identifier: MIT
#include "TuneConvergencePlot.h"

#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_engine.h>

#include <QPen>

#include <algorithm>

namespace hsmc::ui {

TuneConvergencePlot::TuneConvergencePlot(QWidget* parent) : QwtPlot(parent)
{
    setObjectName(QStringLiteral("tuneConvergence"));
    setCanvasBackground(Qt::white);
    setTitle(tr("Best cost so far"));
    setAxisTitle(QwtPlot::xBottom, tr("evaluation"));
    setAxisTitle(QwtPlot::yLeft, tr("cost"));
    setMinimumSize(300, 180);
    auto* grid = new QwtPlotGrid;
    grid->setPen(QColor(0, 0, 0, 30), 0.0);
    grid->attach(this);
    curve_ = new QwtPlotCurve(tr("best cost"));
    curve_->setPen(QColor(0x1f, 0x5f, 0xa8), 2.0);
    curve_->setStyle(QwtPlotCurve::Steps);
    curve_->setRenderHint(QwtPlotItem::RenderAntialiased);
    curve_->attach(this);
    setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
}

void TuneConvergencePlot::clear()
{
    x_.clear();
    y_.clear();
    curve_->setSamples(x_.data(), y_.data(), 0);
    if (!log_) setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
    log_ = true;
    replot();
}

void TuneConvergencePlot::addEvaluations(const std::vector<core::TuneEvaluation>& batch)
{
    for (const core::TuneEvaluation& e : batch) {
        const double best = y_.empty() ? e.cost.cost : std::min(y_.back(), e.cost.cost);
        x_.push_back(static_cast<double>(e.index + 1));
        y_.push_back(best);
        if (log_ && !(best > 0.0)) {
            log_ = false;  // a zero or negative cost has no place on a log axis
            setAxisScaleEngine(QwtPlot::yLeft, new QwtLinearScaleEngine);
        }
    }
    curve_->setSamples(x_.data(), y_.data(), static_cast<int>(x_.size()));
    replot();
}

}  // namespace hsmc::ui
