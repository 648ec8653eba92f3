// SPDX-License-Identifier: MIT
#include "TuneParetoPlot.h"

#include <pagmo/utils/multi_objective.hpp>

#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>

#include <QMouseEvent>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
QwtPlotCurve* dots(const QString& title, QwtSymbol::Style style, const QColor& fill, const QColor& edge, int size,
                   double edgeWidth = 1.0)
{
    auto* c = new QwtPlotCurve(title);
    c->setStyle(QwtPlotCurve::NoCurve);
    c->setSymbol(new QwtSymbol(style, QBrush(fill), QPen(edge, edgeWidth), QSize(size, size)));
    c->setRenderHint(QwtPlotItem::RenderAntialiased);
    return c;
}
}  // namespace

TuneParetoPlot::TuneParetoPlot(QWidget* parent) : QwtPlot(parent)
{
    setObjectName(QStringLiteral("tunePareto"));
    setCanvasBackground(Qt::white);
    setTitle(tr("Pareto front (NSGA-II): click a point to preview it"));
    setMinimumSize(300, 180);
    auto* grid = new QwtPlotGrid;
    grid->setPen(QColor(0, 0, 0, 30), 0.0);
    grid->attach(this);
    all_ = dots(tr("every evaluation"), QwtSymbol::Ellipse, QColor(150, 150, 150, 140), QColor(120, 120, 120, 160), 5);
    all_->attach(this);
    frontCurve_ = dots(tr("front"), QwtSymbol::Ellipse, QColor(0xd9, 0x5f, 0x02), QColor(0x80, 0x30, 0x00), 8);
    frontCurve_->setStyle(QwtPlotCurve::Steps);  // a front of a minimisation is a staircase
    frontCurve_->setPen(QColor(0xd9, 0x5f, 0x02, 160), 1.0);
    frontCurve_->attach(this);
    chosen_ = dots(tr("chosen"), QwtSymbol::Ellipse, Qt::transparent, QColor(0x1f, 0x5f, 0xa8), 16, 2.5);
    chosen_->attach(this);
    canvas()->installEventFilter(this);
    canvas()->setCursor(Qt::PointingHandCursor);
    clear(tr("objective 1"), tr("objective 2"));
}

void TuneParetoPlot::clear(const QString& first, const QString& second)
{
    setAxisTitle(QwtPlot::xBottom, first);
    setAxisTitle(QwtPlot::yLeft, second);
    points_.clear();
    front_.clear();
    selected_.reset();
    refresh();
}

void TuneParetoPlot::addEvaluations(const std::vector<core::TuneEvaluation>& batch)
{
    for (const core::TuneEvaluation& e : batch) {
        if (e.index != points_.size()) continue;  // out of order: never happens, but keep indices true
        const auto& o = e.cost.objectives;
        points_.push_back({o.size() > 0 ? o[0] : 0.0, o.size() > 1 ? o[1] : 0.0});
    }
    front_.clear();
    if (!points_.empty()) {
        for (const auto i : pagmo::non_dominated_front_2d(points_)) front_.push_back(static_cast<std::size_t>(i));
        std::sort(front_.begin(), front_.end(), [this](std::size_t a, std::size_t b) {
            return points_[a][0] != points_[b][0] ? points_[a][0] < points_[b][0] : a < b;
        });
    }
    refresh();
}

void TuneParetoPlot::setSelected(std::optional<std::size_t> index)
{
    selected_ = index && *index < points_.size() ? index : std::nullopt;
    refresh();
}

void TuneParetoPlot::refresh()
{
    QVector<QPointF> all, front, chosen;
    for (const auto& p : points_) all.push_back({p[0], p[1]});
    for (const std::size_t i : front_) front.push_back({points_[i][0], points_[i][1]});
    if (selected_) chosen.push_back({points_[*selected_][0], points_[*selected_][1]});
    all_->setSamples(all);
    frontCurve_->setSamples(front);
    chosen_->setSamples(chosen);
    replot();
}

QPointF TuneParetoPlot::canvasPosition(std::size_t index) const
{
    if (index >= points_.size()) return {};
    return {canvasMap(QwtPlot::xBottom).transform(points_[index][0]),
            canvasMap(QwtPlot::yLeft).transform(points_[index][1])};
}

std::optional<std::size_t> TuneParetoPlot::frontPointAt(const QPointF& canvasPos) const
{
    constexpr double kReach = 8.0;  // pixels
    std::optional<std::size_t> nearest;
    double best = kReach * kReach;
    for (const std::size_t i : front_) {
        const QPointF d = canvasPosition(i) - canvasPos;
        const double d2 = d.x() * d.x() + d.y() * d.y();
        if (d2 <= best) {
            best = d2;
            nearest = i;
        }
    }
    return nearest;
}

bool TuneParetoPlot::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == canvas() && event->type() == QEvent::MouseButtonPress) {
        const auto* m = static_cast<QMouseEvent*>(event);
        if (m->button() == Qt::LeftButton)
            if (const auto i = frontPointAt(m->position())) {
                emit pointClicked(*i);
                return true;
            }
    }
    return QwtPlot::eventFilter(watched, event);
}

}  // namespace hsmc::ui
