// SPDX-License-Identifier: MIT
#include "StudyFigures.h"

#include "QtText.h"

#include "FigureFiles.h"
#include "StudyMapPlot.h"

#include "Palette.h"

#include "control/ControllerKind.h"

#include <qwt_column_symbol.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_histogram.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_renderer.h>
#include <qwt_samples.h>
#include <qwt_text.h>

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

namespace hsmc::ui {

namespace {

using figure::font;
using figure::text;

using io::qs;

QString studyTitle(const core::StudySpec& s, const QString& what)
{
    return s.name.empty() ? what : qs(s.name) + QStringLiteral(": ") + what;
}

QString metricTitle(core::StudyMetric m)
{
    const QString unit = qs(core::metricUnit(m));
    return qs(core::metricLabel(m)) + (unit.isEmpty() ? QString() : QStringLiteral(" [") + unit + ']');
}

void paintMaps(QPainter& painter, const QRectF& rect, const core::StudySpec& s,
               const std::vector<core::CellResult>& results, core::StudyMetric m)
{
    const QRectF area = figure::titled(painter, rect, studyTitle(s, metricTitle(m)));
    StudyMapPlot plots[3];
    const int lanes[3] = {0, 1, -1};
    for (int i = 0; i < 3; ++i) {
        plots[i].setStudy(s, lanes[i], m);
        plots[i].addResults(results);
    }
    // One colour means one value on the two lanes' maps.
    const auto a = plots[0].dataRange();
    const auto b = plots[1].dataRange();
    if (m != core::StudyMetric::Success) {
        const std::pair<double, double> shared{std::min(a.first, b.first), std::max(a.second, b.second)};
        plots[0].setColourRange(shared);
        plots[1].setColourRange(shared);
    }
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    const double w = area.width() / 3.0;
    for (int i = 0; i < 3; ++i) {
        plots[i].refreshNow();
        figure::styleForPrint(plots[i]);
        renderer.render(&plots[i], &painter,
                        QRectF(area.left() + i * w, area.top(), w, area.height()).adjusted(6, 0, -6, -6));
    }
}

// One histogram panel: the lanes' values of metric m, binned alike, overlaid half-transparent.
std::unique_ptr<QwtPlot> histogramPlot(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                       core::StudyMetric m)
{
    auto plot = std::make_unique<QwtPlot>();
    plot->setCanvasBackground(Qt::white);
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
    }
    plot->setAxisTitle(QwtAxis::XBottom, text(metricTitle(m), 9.5));
    plot->setAxisTitle(QwtAxis::YLeft, text(QStringLiteral("cells"), 9.5));
    plot->setAxisFont(QwtAxis::XBottom, font(9));
    plot->setAxisFont(QwtAxis::YLeft, font(9));
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(0, 0, 0, 55), 0.0, Qt::DashLine);
    grid->attach(plot.get());

    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const auto& c : results)
        for (const auto& o : c.lanes) {
            const double v = core::metricValue(o, m);
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (!(lo <= hi)) {
        plot->setTitle(text(QStringLiteral("%1: no finite values").arg(qs(core::metricLabel(m))), 10));
        return plot;
    }
    if (!(hi > lo)) {
        lo -= 0.5;
        hi += 0.5;
    }
    constexpr int kBins = 24;
    const double width = (hi - lo) / kBins;
    const std::size_t laneCount = s.base.lanes.size();
    for (std::size_t l = 0; l < laneCount; ++l) {
        std::vector<double> counts(kBins, 0.0);
        std::size_t missing = 0;
        for (const auto& c : results) {
            if (l >= c.lanes.size()) continue;
            const double v = core::metricValue(c.lanes[l], m);
            if (!std::isfinite(v)) {
                ++missing;
                continue;
            }
            const int bin = std::clamp(static_cast<int>((v - lo) / width), 0, kBins - 1);
            counts[static_cast<std::size_t>(bin)] += 1.0;
        }
        QVector<QwtIntervalSample> samples;
        for (int i = 0; i < kBins; ++i)
            samples.push_back(
                QwtIntervalSample(counts[static_cast<std::size_t>(i)], lo + i * width, lo + (i + 1) * width));
        const auto& kind = core::controllerKind(s.base.lanes[l].controller);
        // Cells without a value (a run that never settled, or stopped) are counted in the legend.
        auto* h = new QwtPlotHistogram(qs(kind.displayName) +
                                       (missing ? QStringLiteral(" (%1 without a value)").arg(missing) : QString()));
        QColor fill = palette::laneColour(kind);
        fill.setAlpha(110);
        h->setBrush(fill);
        h->setPen(QPen(palette::laneColour(kind), 1.0));
        h->setStyle(QwtPlotHistogram::Columns);
        h->setSamples(samples);
        h->attach(plot.get());
    }
    auto* legend = new QwtPlotLegendItem;
    legend->setAlignmentInCanvas(Qt::AlignTop | Qt::AlignRight);
    legend->setMaxColumns(1);
    legend->setFont(font(8.5));
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 225));
    legend->attach(plot.get());
    plot->setTitle(text(qs(core::metricLabel(m)), 10.5));
    plot->replot();
    return plot;
}

void paintDistributions(QPainter& painter, const QRectF& rect, const core::StudySpec& s,
                        const std::vector<core::CellResult>& results)
{
    const QRectF area =
        figure::titled(painter, rect, studyTitle(s, QStringLiteral("distributions over %1 draws").arg(results.size())));
    const core::StudyMetric metrics[2] = {core::StudyMetric::SettlingTime, core::StudyMetric::RmsULastSecond};
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardLegend, true);
    const double w = area.width() / 2.0;
    for (int i = 0; i < 2; ++i) {
        const auto plot = histogramPlot(s, results, metrics[i]);
        renderer.render(plot.get(), &painter,
                        QRectF(area.left() + i * w, area.top(), w, area.height()).adjusted(6, 0, -6, -6));
    }
}

}  // namespace

QImage StudyFigures::mapImage(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                              core::StudyMetric m, const StudyFigureSize& size)
{
    return figure::image(size, [&](QPainter& p, const QRectF& r) { paintMaps(p, r, s, results, m); });
}

QByteArray StudyFigures::mapPng(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                core::StudyMetric m, const StudyFigureSize& size)
{
    return figure::png(size, [&](QPainter& p, const QRectF& r) { paintMaps(p, r, s, results, m); });
}

QByteArray StudyFigures::mapSvg(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                core::StudyMetric m, const StudyFigureSize& size)
{
    return figure::svg(size, studyTitle(s, metricTitle(m)), QStringLiteral("HSMC Lab, hsmc-cli study"),
                       [&](QPainter& p, const QRectF& r) { paintMaps(p, r, s, results, m); });
}

QByteArray StudyFigures::distributionsPng(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                          const StudyFigureSize& size)
{
    return figure::png(size, [&](QPainter& p, const QRectF& r) { paintDistributions(p, r, s, results); });
}

QByteArray StudyFigures::distributionsSvg(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                          const StudyFigureSize& size)
{
    return figure::svg(size, studyTitle(s, QStringLiteral("distributions")), QStringLiteral("HSMC Lab, hsmc-cli study"),
                       [&](QPainter& p, const QRectF& r) { paintDistributions(p, r, s, results); });
}

}  // namespace hsmc::ui
