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
    failed_.clear();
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
        failed_.push_back(e.cost.failures > 0);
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
    // The scales fit the evaluations whose runs all finished: a fall's penalty (thousands) would
    // squeeze every real trade-off into a corner. The falls lie off the canvas; the footer counts them.
    double lo[2] = {0.0, 0.0}, hi[2] = {0.0, 0.0};
    std::size_t kept = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (failed_[i]) continue;
        for (int a = 0; a < 2; ++a) {
            lo[a] = kept == 0 ? points_[i][a] : std::min(lo[a], points_[i][a]);
            hi[a] = kept == 0 ? points_[i][a] : std::max(hi[a], points_[i][a]);
        }
        ++kept;
    }
    const std::size_t fell = points_.size() - kept;
    if (kept > 0 && fell > 0) {
        const int axes[2] = {QwtPlot::xBottom, QwtPlot::yLeft};
        for (int a = 0; a < 2; ++a) {
            const double pad = hi[a] > lo[a] ? 0.05 * (hi[a] - lo[a]) : std::max(std::abs(hi[a]) * 0.05, 1e-9);
            setAxisScale(axes[a], lo[a] - pad, hi[a] + pad);
        }
    } else {
        setAxisAutoScale(QwtPlot::xBottom);
        setAxisAutoScale(QwtPlot::yLeft);
    }
    QString footer;
    if (fell > 0 && kept > 0)
        footer = fell == 1 ? tr("1 evaluation fell or diverged: off the plot")
                           : tr("%1 evaluations fell or diverged: off the plot").arg(fell);
    setFooter(footer);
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
