// SPDX-License-Identifier: MIT
#include "TuneFigures.h"

#include "Palette.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>

#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace hsmc::ui {

namespace {

const QString kDescription = QStringLiteral("HSMC Lab, hsmc-cli tune");

std::unique_ptr<QwtPlot> emptyPlot(const QString& x, const QString& y)
{
    auto plot = std::make_unique<QwtPlot>();
    plot->setCanvasBackground(Qt::white);
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
    }
    plot->setAxisTitle(QwtAxis::XBottom, figure::text(x, 9.5));
    plot->setAxisTitle(QwtAxis::YLeft, figure::text(y, 9.5));
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(0, 0, 0, 55), 0.0, Qt::DashLine);
    grid->attach(plot.get());
    return plot;
}

QwtPlotCurve* dots(const QString& name, const QPolygonF& points, const QColor& colour, int size)
{
    auto* c = new QwtPlotCurve(name);
    c->setStyle(QwtPlotCurve::NoCurve);
    c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour, 0.0), QSize(size, size)));
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    c->setSamples(points);
    return c;
}

void addLegend(QwtPlot& plot, Qt::Alignment where)
{
    auto* legend = new QwtPlotLegendItem;
    legend->setAlignmentInCanvas(where);
    legend->setMaxColumns(1);
    legend->setFont(figure::font(8.5));
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 225));
    legend->attach(&plot);
}

void render(QwtPlot& plot, QPainter& painter, const QRectF& area)
{
    figure::styleForPrint(plot);
    plot.replot();
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.render(&plot, &painter, area.adjusted(8, 0, -8, -8));
}

QwtPlotCurve* bestCurve(const QPolygonF& best)
{
    auto* curve = new QwtPlotCurve(QStringLiteral("best so far"));
    curve->setPen(QPen(palette::effort(), 2.0));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setSamples(best);
    return curve;
}

// Two panels: every evaluation with the best so far (log cost when it spans more than two
// decades, as it does when some candidates fail and pay the penalty), and the best so far from the
// end of the first population on, zoomed on a linear axis, where the algorithm's refinement shows.
void paintConvergence(QPainter& painter, const QRectF& rect, const core::TuneResult& r, const QString& title)
{
    const QRectF area = figure::titled(painter, rect, title);
    QPolygonF all, best;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double sofar = lo;
    double afterFirst = lo;  // the best of the first population
    for (const core::TuneEvaluation& e : r.evaluations) {
        const double x = double(e.index + 1);
        const double c = e.cost.cost;
        if (!std::isfinite(c)) continue;
        all << QPointF(x, c);
        lo = std::min(lo, c);
        hi = std::max(hi, c);
        if (c < sofar) {
            // A step: the previous best holds up to this evaluation.
            if (!best.isEmpty()) best << QPointF(x, sofar);
            sofar = c;
            best << QPointF(x, c);
        }
        if (e.index < std::max<std::size_t>(r.population, 1)) afterFirst = sofar;
    }
    const double last = double(std::max<std::size_t>(r.evaluations.size(), 1));
    if (!best.isEmpty()) best << QPointF(last, sofar);

    auto overview = emptyPlot(QStringLiteral("evaluation"), QStringLiteral("cost"));
    overview->setTitle(figure::text(QStringLiteral("every evaluation"), 10.5));
    if (lo > 0.0 && hi / lo > 100.0) overview->setAxisScaleEngine(QwtAxis::YLeft, new QwtLogScaleEngine);
    overview->setAxisScale(QwtAxis::XBottom, 0.0, last);
    dots(QStringLiteral("one evaluation"), all, QColor(0x1f, 0x77, 0xb4, 70), 4)->attach(overview.get());
    bestCurve(best)->attach(overview.get());
    addLegend(*overview, Qt::AlignTop | Qt::AlignRight);

    auto zoom = emptyPlot(QStringLiteral("evaluation"), QStringLiteral("best cost so far"));
    zoom->setTitle(figure::text(QStringLiteral("after the first population (zoomed)"), 10.5));
    zoom->setAxisScale(QwtAxis::XBottom, 0.0, last);
    if (std::isfinite(sofar) && std::isfinite(afterFirst)) {
        const double span = std::max(afterFirst - sofar, 1e-9 * std::max(1.0, std::abs(sofar)));
        zoom->setAxisScale(QwtAxis::YLeft, sofar - 0.08 * span, afterFirst + 0.08 * span);
    }
    dots(QStringLiteral("one evaluation"), all, QColor(0x1f, 0x77, 0xb4, 70), 4)->attach(zoom.get());
    bestCurve(best)->attach(zoom.get());

    const double w = area.width() / 2.0;
    render(*overview, painter, QRectF(area.left(), area.top(), w, area.height()));
    render(*zoom, painter, QRectF(area.left() + w, area.top(), w, area.height()));
}

// The q-quantile of v (v not empty).
double quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * double(v.size() - 1))];
}

void paintPareto(QPainter& painter, const QRectF& rect, const core::TuneResult& r, const TuneParetoAxes& axes,
                 const QString& title)
{
    auto plot = emptyPlot(axes.x, axes.y);
    QPolygonF all, front;
    std::vector<double> xs, ys;
    for (const core::TuneEvaluation& e : r.evaluations) {
        if (e.cost.objectives.size() < 2) continue;
        const QPointF p(e.cost.objectives[0], e.cost.objectives[1]);
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
        all << p;
        xs.push_back(p.x());
        ys.push_back(p.y());
    }
    for (const std::size_t i : r.pareto) {
        const auto& o = r.evaluations[i].cost.objectives;
        if (o.size() >= 2) front << QPointF(o[0], o[1]);
    }
    // Failed runs sit at the penalty, far from the rest: the axes cover the front, the paper's
    // point and the better 80 % of the evaluations; the legend counts what falls outside.
    QRectF box = front.boundingRect();
    if (axes.paper) box = box.united(QRectF(QPointF(axes.paper->first, axes.paper->second), QSizeF(0, 0)));
    if (!xs.empty()) {
        box.setRight(std::max(box.right(), quantile(xs, 0.8)));
        box.setBottom(std::max(box.bottom(), quantile(ys, 0.8)));
        box.setLeft(std::min(box.left(), *std::min_element(xs.begin(), xs.end())));
        box.setTop(std::min(box.top(), *std::min_element(ys.begin(), ys.end())));
    }
    const double mx = std::max(box.width(), 1e-9) * 0.05;
    const double my = std::max(box.height(), 1e-9) * 0.05;
    box.adjust(-mx, -my, mx, my);
    int outside = 0;
    for (const QPointF& p : all)
        if (!box.contains(p)) ++outside;
    plot->setAxisScale(QwtAxis::XBottom, box.left(), box.right());
    plot->setAxisScale(QwtAxis::YLeft, box.top(), box.bottom());

    const QString everyOne = outside > 0 ? QStringLiteral("every evaluation (%1 beyond the axes)").arg(outside)
                                         : QStringLiteral("every evaluation");
    dots(everyOne, all, QColor(0x80, 0x80, 0x80, 110), 4)->attach(plot.get());
    auto* line = new QwtPlotCurve(QStringLiteral("non-dominated front (%1)").arg(front.size()));
    line->setPen(QPen(palette::effort(), 1.5));
    line->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(palette::effort()), QPen(palette::ink(), 0.8), QSize(7, 7)));
    line->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    line->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    line->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    line->setSamples(front);
    line->attach(plot.get());
    if (axes.paper) {
        // A curve of one point, so that the legend names it.
        auto* paper = new QwtPlotCurve(QStringLiteral("the paper's gains"));
        paper->setStyle(QwtPlotCurve::NoCurve);
        paper->setSymbol(
            new QwtSymbol(QwtSymbol::Star1, QBrush(palette::ink()), QPen(palette::ink(), 2.0), QSize(13, 13)));
        paper->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
        paper->setSamples(QPolygonF{QPointF(axes.paper->first, axes.paper->second)});
        paper->attach(plot.get());
    }
    addLegend(*plot, Qt::AlignTop | Qt::AlignRight);
    render(*plot, painter, figure::titled(painter, rect, title));
}

}  // namespace

QByteArray TuneFigures::convergencePng(const core::TuneResult& r, const QString& title, const StudyFigureSize& size)
{
    return figure::png(size, [&](QPainter& p, const QRectF& rect) { paintConvergence(p, rect, r, title); });
}

QByteArray TuneFigures::convergenceSvg(const core::TuneResult& r, const QString& title, const StudyFigureSize& size)
{
    return figure::svg(size, title, kDescription,
                       [&](QPainter& p, const QRectF& rect) { paintConvergence(p, rect, r, title); });
}

QByteArray TuneFigures::paretoPng(const core::TuneResult& r, const TuneParetoAxes& axes, const QString& title,
                                  const StudyFigureSize& size)
{
    return figure::png(size, [&](QPainter& p, const QRectF& rect) { paintPareto(p, rect, r, axes, title); });
}

QByteArray TuneFigures::paretoSvg(const core::TuneResult& r, const TuneParetoAxes& axes, const QString& title,
                                  const StudyFigureSize& size)
{
    return figure::svg(size, title, kDescription,
                       [&](QPainter& p, const QRectF& rect) { paintPareto(p, rect, r, axes, title); });
}

}  // namespace hsmc::ui
