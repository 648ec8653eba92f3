// SPDX-License-Identifier: MIT
#include "PlotStyle.h"

#include "Palette.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>

namespace hsmc::ui {

PlotLook defaultPlotLook()
{
    PlotLook look;
    look.frame = QColor(0xbb, 0xbb, 0xbb);
    look.grid = palette::grid();
    return look;
}

QwtPlotGrid* stylePlot(QwtPlot* plot, const PlotLook& look)
{
    plot->setAutoReplot(false);
    plot->setCanvasBackground(Qt::white);
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
        // Every frame replots every plot, so Qwt's own backing store only costs: a new canvas-sized
        // pixmap per replot (malloc, page faults, fill) and a copy into the window's backing store,
        // which Qt double-buffers already. Without it the canvas paints straight into the window.
        canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, false);
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
        if (look.frame.isValid()) {
            QPalette pal = canvas->palette();
            pal.setColor(QPalette::Base, Qt::white);
            pal.setColor(QPalette::WindowText, look.frame);
            canvas->setPalette(pal);
            canvas->setBackgroundRole(QPalette::Base);
            canvas->setAutoFillBackground(true);
        }
    }
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(look.grid.isValid() ? look.grid : palette::grid(), 0.0, Qt::SolidLine);
    grid->enableXMin(look.minorX);
    grid->attach(plot);
    return grid;
}

QPen signalPen(const core::SignalInfo& signal, const QColor& lane, bool presentation)
{
    const double base = presentation ? 2.5 : 1.0;
    if (signal.kind == core::SignalKind::Surface) {
        QColor c = lane;
        c.setAlphaF(0.55f);
        QPen pen(c, base * 0.8);
        static const Qt::PenStyle styles[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
        pen.setStyle(styles[signal.index % 3]);
        return pen;
    }
    // On screen S_n stands out by being solid and opaque; on a projector by being thicker too.
    if (signal.kind == core::SignalKind::TopSurface && presentation) return QPen(lane, base * 1.4);
    return QPen(lane, base);
}

QPen signalPen(const core::SignalInfo& signal, const QColor& lane, bool presentation, int nth)
{
    QPen pen = signalPen(signal, lane, presentation);
    if (nth <= 0 || signal.kind == core::SignalKind::Surface) return pen;
    static const Qt::PenStyle styles[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine, Qt::DashDotDotLine};
    pen.setColor(nth % 2 == 1 ? lane.darker(160) : lane.lighter(135));
    pen.setStyle(styles[(nth - 1) % 4]);
    return pen;
}

QPen referencePen(const core::SignalInfo& signal, const QColor& lane, bool presentation)
{
    // 40 % of the lane's colour over white: pale beside the live line, still the lane's hue.
    const auto mix = [](int c) { return static_cast<int>(0.4 * c + 0.6 * 255 + 0.5); };
    const QColor pale(mix(lane.red()), mix(lane.green()), mix(lane.blue()));
    QPen pen(pale, presentation ? 5.0 : 2.5);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    if (signal.kind == core::SignalKind::Surface) {
        static const Qt::PenStyle styles[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
        pen.setStyle(styles[signal.index % 3]);
    }
    return pen;
}

}  // namespace hsmc::ui
