// SPDX-License-Identifier: MIT
#include "FigureRenderer.h"

#include <qwt_legend_data.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <QBuffer>
#include <QPainter>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace hsmc::report {

namespace {

QFont font(double pt, bool bold = false)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(pt);
    f.setBold(bold);
    return f;
}

QwtText text(const QString& s, double pt, bool bold = false)
{
    QwtText t(s);
    t.setFont(font(pt, bold));
    return t;
}

// The y range of every series over [from, to], with a margin; nullopt-like flag when empty.
bool rangeOver(const FigureSpec& spec, double from, double to, double& lo, double& hi)
{
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const auto& s : spec.series)
        for (qsizetype i = 0; i < s.t.size(); ++i)
            if (s.t[i] >= from && s.t[i] <= to && std::isfinite(s.y[i])) {
                lo = std::min(lo, s.y[i]);
                hi = std::max(hi, s.y[i]);
            }
    if (!(lo <= hi)) return false;
    double span = hi - lo;
    const double mag = std::max(std::abs(lo), std::abs(hi));
    if (span < 1e-12 * std::max(mag, 1.0)) span = std::max(mag * 0.1, 1e-6);
    lo -= 0.06 * span;
    hi += 0.06 * span;
    return true;
}

std::unique_ptr<QwtPlot> makePlot(const FigureSpec& spec, const QString& title, double from, double to, bool zoom,
                                  double penWidth)
{
    auto plot = std::make_unique<QwtPlot>();
    plot->setTitle(text(title, 10.5));
    plot->setCanvasBackground(Qt::white);
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
    }
    plot->setAxisTitle(QwtPlot::xBottom, text(QStringLiteral("time t [s]"), 10));
    plot->setAxisTitle(QwtPlot::yLeft, text(spec.yTitle, 10));
    plot->setAxisFont(QwtPlot::xBottom, font(9));
    plot->setAxisFont(QwtPlot::yLeft, font(9));
    plot->setAxisScale(QwtPlot::xBottom, from, to);
    double lo = 0, hi = 0;
    if (rangeOver(spec, from, to, lo, hi)) plot->setAxisScale(QwtPlot::yLeft, lo, hi);
    plot->setAxisMaxMajor(QwtPlot::xBottom, zoom ? 5 : 8);

    auto* grid = new QwtPlotGrid;
    grid->enableXMin(true);
    grid->enableYMin(true);
    grid->setMajorPen(QColor(0, 0, 0, 55), 0.0, Qt::DashLine);
    grid->setMinorPen(QColor(0, 0, 0, 22), 0.0, Qt::DotLine);
    grid->attach(plot.get());

    // Overlaid chattering traces hide each other: stack them by amplitude over the shown span,
    // the widest at the back, so a small residual drawn after a large one stays visible.
    auto spread = [from, to](const FigureSeries& s) {
        double low = 0.0, high = 0.0;
        bool any = false;
        for (int i = 0; i < s.t.size() && i < s.y.size(); ++i) {
            if (s.t[i] < from || s.t[i] > to) continue;
            low = any ? std::min(low, s.y[i]) : s.y[i];
            high = any ? std::max(high, s.y[i]) : s.y[i];
            any = true;
        }
        return high - low;
    };
    double widest = 0.0;
    for (const auto& s : spec.series) widest = std::max(widest, spread(s));
    for (const auto& s : spec.series) {
        auto* curve = new QwtPlotCurve(s.label);
        curve->setZ(20.0 /* Qwt's default curve z */ + (widest > 0.0 ? 1.0 - spread(s) / widest : 0.0));
        curve->setPen(s.color, penWidth);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        curve->setSamples(s.t, s.y);
        curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        curve->attach(plot.get());
    }

    if (zoom) {  // the legend of panel (a) serves both; here it would hide the detail zoomed into
        plot->replot();
        return plot;
    }
    auto* legend = new QwtPlotLegendItem;
    legend->setAlignmentInCanvas(Qt::AlignTop | Qt::AlignRight);
    legend->setMaxColumns(1);
    legend->setFont(font(8.5));
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 225));
    legend->setBorderPen(QPen(QColor(0, 0, 0, 90), 0.0));
    legend->setBorderRadius(3);
    legend->setMargin(4);
    legend->setSpacing(4);
    legend->setItemMargin(1);
    legend->attach(plot.get());
    plot->replot();
    return plot;
}

void paint(QPainter& painter, const QRectF& rect, const FigureSpec& spec, double dpi)
{
    painter.fillRect(rect, Qt::white);
    double tEnd = 0.0;
    for (const auto& s : spec.series)
        if (!s.t.isEmpty()) tEnd = std::max(tEnd, s.t.back());
    const double penWidth = std::max(1.0, 1.4 * dpi / 96.0);

    const double titleHeight = rect.height() * 0.085;
    painter.setFont(font(12, true));
    painter.setPen(Qt::black);
    painter.drawText(QRectF(rect.left(), rect.top(), rect.width(), titleHeight), Qt::AlignCenter, spec.title);

    const double top = rect.top() + titleHeight;
    const double h = rect.height() - titleHeight;
    const double gap = rect.width() * 0.01;
    const double wa = (rect.width() - gap) * 0.6;
    const QRectF ra(rect.left(), top, wa, h);
    const QRectF rb(rect.left() + wa + gap, top, rect.width() - wa - gap, h);

    const auto full = makePlot(spec, QStringLiteral("(a) time series"), 0.0, tEnd > 0 ? tEnd : 1.0, false, penWidth);
    const auto zoom =
        makePlot(spec, QString("(b) zoom, %1–%2 s").arg(spec.zoomFrom, 0, 'g', 3).arg(spec.zoomTo, 0, 'g', 3),
                 spec.zoomFrom, spec.zoomTo, true, std::max(1.0, 0.7 * penWidth));
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardLegend, true);  // the legend is drawn inside the canvas
    renderer.render(full.get(), &painter, ra.adjusted(4, 0, -4, -4));
    renderer.render(zoom.get(), &painter, rb.adjusted(4, 0, -4, -4));
}

}  // namespace

QImage renderFigureImage(const FigureSpec& spec, const FigureSize& size)
{
    QImage image(size.widthPx, size.heightPx, QImage::Format_ARGB32);
    const int dotsPerMeter = static_cast<int>(std::lround(size.dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    paint(painter, QRectF(0, 0, size.widthPx, size.heightPx), spec, size.dpi);
    painter.end();
    return image;
}

QByteArray renderFigurePng(const FigureSpec& spec, const FigureSize& size)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    renderFigureImage(spec, size).save(&buffer, "PNG");
    return bytes;
}

QByteArray renderFigureSvg(const FigureSpec& spec, const FigureSize& size)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setTitle(spec.title);
    generator.setDescription(QStringLiteral("HSMC Lab, hsmc-cli reproduce"));
    generator.setResolution(static_cast<int>(std::lround(size.dpi)));
    generator.setSize(QSize(size.widthPx, size.heightPx));
    generator.setViewBox(QRectF(0, 0, size.widthPx, size.heightPx));
    QPainter painter(&generator);
    paint(painter, QRectF(0, 0, size.widthPx, size.heightPx), spec, size.dpi);
    painter.end();
    return bytes;
}

}  // namespace hsmc::report
