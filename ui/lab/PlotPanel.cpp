// SPDX-License-Identifier: MIT
#include "PlotPanel.h"

#include "CanvasAligner.h"
#include "TraceSeries.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"
#include "widgets/PlotStyle.h"

#include "sim/Scenario.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPen>

#include <qwt_legend_data.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent)
{
    const core::Scenario defaults;  // core's default pair of lanes
    lanes_[0] = &laneKind(defaults, 0);
    lanes_[1] = &laneKind(defaults, 1);
    grid_ = new QGridLayout(this);
    grid_->setContentsMargins(4, 2, 4, 2);
    grid_->setHorizontalSpacing(6);
    grid_->setVerticalSpacing(3);
    for (int c = 0; c < 2; ++c) {
        header_[c] = new QLabel(this);
        header_[c]->setAlignment(Qt::AlignCenter);
        header_[c]->setMinimumWidth(60);
        header_[c]->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        grid_->addWidget(header_[c], 0, c);
        grid_->setColumnStretch(c, 1);  // a fair side by side: both columns equally wide
    }
    updateHeaders();
}

PlotPanel::~PlotPanel() = default;

void PlotPanel::setLanes(const core::ControllerKind& left, const core::ControllerKind& right)
{
    if (lanes_[0] == &left && lanes_[1] == &right) return;
    lanes_[0] = &left;
    lanes_[1] = &right;
    marks_.setLaneNames(laneName(0), laneName(1));
    attachCurves();  // the overlay's curve titles name the lanes
    applyStyle();    // and the pens take their colours
}

QString PlotPanel::laneName(int lane) const
{
    return ui::laneName(*lanes_[lane]);
}

QColor PlotPanel::laneColour(int lane) const
{
    return palette::laneColour(*lanes_[lane]);
}

void PlotPanel::updateHeaders()
{
    // On a projector the column titles are a step above the (already enlarged) application font.
    const double pt = presentation_ ? font().pointSizeF() * 1.2 : 11.0;
    auto css = [pt](const QColor& c) {
        return QStringLiteral("QLabel { color: %1; font-weight: bold; font-size: %2pt; padding: 2px; }")
            .arg(c.name())
            .arg(pt, 0, 'f', 1);
    };
    if (overlay_) {
        header_[0]->setText(QStringLiteral("<span style='color:%1'>%2</span> vs <span style='color:%3'>%4</span>")
                                .arg(laneColour(0).name(), laneName(0), laneColour(1).name(), laneName(1)));
        header_[0]->setToolTip({});
        header_[0]->setStyleSheet(css(palette().windowText().color()));
        header_[1]->hide();
    } else {
        for (int c = 0; c < 2; ++c) {
            const QString tag = laneTag(*lanes_[c]);
            header_[c]->setText(tag.isEmpty() ? laneName(c) : QStringLiteral("%1 · %2").arg(laneName(c), tag));
            header_[c]->setToolTip(laneToolTip(*lanes_[c]));
            header_[c]->setStyleSheet(css(laneColour(c)));
        }
        header_[1]->show();
    }
}

QwtPlot* PlotPanel::makePlot(int row, int column, const QString& yTitle, const QString& caption)
{
    auto* plot = new QwtPlot(this);
    plot->setObjectName(QStringLiteral("plot_r%1_c%2").arg(row).arg(column));
    stylePlot(plot, defaultPlotLook());
    plot->plotLayout()->setAlignCanvasToScales(true);
    // An explicit minimum overrides Qwt's (which wants ~470 px for the tick labels): the grid must
    // fit a 1366-px laptop beside the docks.
    plot->setMinimumSize(150, 90);
    // Qwt wraps an axis title longer than its axis wherever a line ends ("s, Sₙ (rad/" over "s)"
    // on a short row): fitAxisTitle() breaks it before the unit instead, when the canvas resizes.
    QwtText title(yTitle);
    title.setRenderFlags(Qt::AlignHCenter);
    plot->setProperty("hsmcYTitle", yTitle);
    plot->setAxisTitle(QwtAxis::YLeft, title);
    plot->canvas()->installEventFilter(this);

    auto* zero = new QwtPlotMarker;
    zero->setLineStyle(QwtPlotMarker::HLine);
    zero->setLinePen(QColor(0x99, 0x99, 0x99), 0.0, Qt::SolidLine);
    zero->setYValue(0.0);
    zero->setZ(5);
    zero->attach(plot);

    auto* label = new QwtPlotTextLabel;
    QwtText text(caption);
    text.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
    text.setColor(QColor(0x44, 0x44, 0x44));
    text.setBackgroundBrush(QColor(255, 255, 255, 200));
    label->setText(text);
    label->setMargin(4);
    label->setZ(40);
    label->attach(plot);

    auto* legend = new QwtPlotLegendItem;
    legend->setAlignmentInCanvas(Qt::AlignRight | Qt::AlignTop);
    legend->setMaxColumns(4);
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 210));
    legend->setBorderPen(QColor(0xcc, 0xcc, 0xcc));
    legend->setBorderRadius(3);
    legend->setMargin(2);
    legend->setSpacing(2);
    legend->setItemMargin(0);
    legend->setZ(50);
    legend->attach(plot);

    auto* zoomer = new QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YLeft, plot->canvas(), false);
    zoomer->setRubberBandPen(QPen(QColor(0x33, 0x33, 0x33), 1, Qt::DashLine));
    zoomer->setTrackerMode(QwtPicker::ActiveOnly);
    zoomer->setTrackerPen(QColor(0x33, 0x33, 0x33));
    connect(zoomer, &QwtPlotZoomer::zoomed, this, [this, zoomer](const QRectF&) {
        if (zoomer->zoomRectIndex() == 0) resetZoom();
    });
    rows_[row].zoomer[column] = zoomer;

    auto* panner = new QwtPlotPanner(plot->canvas());
    panner->setMouseButton(Qt::MiddleButton);
    auto* magnifier = new QwtPlotMagnifier(plot->canvas());
    magnifier->setMouseButton(Qt::NoButton);  // the right button belongs to the zoomer
    magnifier->setWheelFactor(1.15);

    plot->setToolTip(tr("Drag: zoom · Right click: zoom out · Middle drag: pan · Wheel: magnify"));
    return plot;
}

void PlotPanel::setPlant(std::shared_ptr<const core::Plant> plant, double ts, bool truePlant)
{
    plant_ = std::move(plant);
    ts_ = ts;
    marks_.clear();  // a new plant's run starts without marks
    for (TraceBuffer& b : buffers_) {
        b.setSignals(plant_ ? core::plotSignals(*plant_, truePlant) : std::vector<core::SignalInfo>{});
        b.configure(windowSeconds_ > 0 ? windowSeconds_ : 10.0, ts_);
    }
    setRows(plant_ ? defaultPlotRows(*plant_) : std::vector<PlotRow>{});
}

void PlotPanel::setRows(std::vector<PlotRow> specs)
{
    for (Row& r : rows_) {
        for (QwtPlot* p : r.plot) {
            grid_->removeWidget(p);
            delete p;  // owns its curves, markers, zoomer, panner and magnifier
        }
    }
    rows_.clear();
    specs_ = std::move(specs);
    const std::vector<core::SignalInfo>& catalog = buffers_[0].catalog();
    positionRows_ = 0;
    for (const PlotRow& spec : specs_) positionRows_ += isPositionRow(spec, catalog) ? 1 : 0;

    // A plant with fewer rows than the last one: the old rows' stretch would leave a blank band.
    for (int r = 1; r < grid_->rowCount(); ++r) grid_->setRowStretch(r, 0);
    rows_.resize(specs_.size());
    zoom_.setRows(static_cast<int>(specs_.size()));
    for (std::size_t r = 0; r < specs_.size(); ++r) {
        Row& row = rows_[r];
        for (const std::string& id : specs_[r].signalIds)
            if (const int k = buffers_[0].signalIndex(id); k >= 0) row.indices.push_back(k);
        for (int c = 0; c < 2; ++c) {
            row.plot[c] = makePlot(static_cast<int>(r), c, specs_[r].yTitle, specs_[r].caption);
            grid_->addWidget(row.plot[c], static_cast<int>(r) + 1, c);
            grid_->setRowStretch(static_cast<int>(r) + 1, 1);
            const bool last = r + 1 == specs_.size();
            CanvasAligner::showTimeAxis(row.plot[c], last);
            if (last) row.plot[c]->setAxisTitle(QwtAxis::XBottom, tr("t (s)"));
        }
        for (int lane = 0; lane < 2; ++lane) {
            for (const int k : row.indices) {
                auto* curve = new QwtPlotCurve(signalSymbol(catalog[static_cast<std::size_t>(k)]));
                curve->setData(new TraceSeries(&buffers_[lane], k, &windowSeconds_));
                // 20k points per curve at 1 kHz: clip to the canvas and let Qwt drop the points that
                // fall on the same pixel (the whole-run view is already decimated per bucket).
                curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
                curve->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
                curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
                curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
                curve->setZ(20 + lane);
                row.curves[lane].push_back(curve);
            }
        }
    }
    grid_->setRowStretch(0, 0);
    // The marks of the run so far, on the new plots.
    std::vector<std::vector<QwtPlot*>> plots;
    for (const Row& row : rows_) plots.push_back({row.plot[0], row.plot[1]});
    marks_.setPlots(std::move(plots));
    buildGhosts();
    attachCurves();
    applyStyle();
    dirty_ = true;
    emit plotsRebuilt();
}

void PlotPanel::attachCurves()
{
    const std::vector<core::SignalInfo>& catalog = buffers_[0].catalog();
    for (Row& row : rows_) {
        const bool multi = overlay_ || row.indices.size() > 1;
        for (int lane = 0; lane < 2; ++lane) {
            QwtPlot* target = row.plot[overlay_ ? 0 : lane];
            for (std::size_t k = 0; k < row.curves[lane].size(); ++k) {
                QwtPlotCurve* curve = row.curves[lane][k];
                const QString t = signalSymbol(catalog[static_cast<std::size_t>(row.indices[k])]);
                curve->setTitle(overlay_ ? QStringLiteral("%1 %2").arg(laneName(lane), t) : t);
                curve->setItemAttribute(QwtPlotItem::Legend, multi);
                curve->attach(target);
            }
        }
        attachGhosts(row);
        row.plot[1]->setVisible(!overlay_);
    }
    updateHeaders();
}

void PlotPanel::setSamplePeriod(double ts)
{
    ts_ = ts;
    for (TraceBuffer& b : buffers_) b.configure(windowSeconds_ > 0 ? windowSeconds_ : 10.0, ts_);
    dirty_ = true;
}

void PlotPanel::setWindow(double seconds)
{
    windowSeconds_ = seconds > 0.0 ? seconds : 0.0;
    if (windowSeconds_ > 0.0)
        for (TraceBuffer& b : buffers_) b.configure(windowSeconds_, ts_);
    for (Row& r : rows_)
        for (QwtPlotCurve* c : r.curves[0]) c->itemChanged();
    resetZoom();
}

void PlotPanel::setOverlay(bool on)
{
    if (overlay_ == on) return;
    overlay_ = on;
    marks_.setOverlay(on);
    attachCurves();
    dirty_ = true;
}

void PlotPanel::setPresentation(bool on)
{
    presentation_ = on;
    marks_.setPresentation(on);
    applyStyle();
}

void PlotPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    // Presentation mode enlarges the application font: the plot texts follow it.
    if (event->type() == QEvent::FontChange && presentation_) applyStyle();
}

void PlotPanel::append(int lane, const core::Sample& s)
{
    TraceBuffer& b = buffers_[lane];
    if (!b.empty() && s.t < b.lastTime()) b.clear();
    b.add(s);
    dirty_ = true;
}

void PlotPanel::clear()
{
    for (TraceBuffer& b : buffers_) b.clear();
    marks_.clear();
    resetZoom();
}

void PlotPanel::addEdit(double t, const core::Event& e)
{
    if (marks_.add(t, e)) dirty_ = true;
}

void PlotPanel::setEditBaseline(const core::Scenario& s)
{
    marks_.setBaseline(s);
}

void PlotPanel::releaseEdits()
{
    marks_.release();
    dirty_ = true;
}

void PlotPanel::resetZoom()
{
    zoom_.resume();
    dirty_ = true;
}

void PlotPanel::showTime(double t)
{
    const double tLast = std::max(buffers_[0].lastTime(), buffers_[1].lastTime());
    const auto [x0, x1] = zoom_.xRange(tLast, windowSeconds_);
    if (t >= x0 && t <= x1) return;
    const double half = 0.5 * (x1 - x0);
    const double from = std::max(0.0, t - half);
    zoom_.hold(from, from + 2.0 * half);
    dirty_ = true;
}

void PlotPanel::detectUserZoom()
{
    // The zoomer, panner and magnifier change a plot's scales directly; what differs from what
    // this panel set last frame was the user, and the link spreads it to the other plots.
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        for (QwtPlot* p : rows_[r].plot) {
            if (!p->isVisibleTo(this)) continue;
            const QwtInterval x = p->axisInterval(QwtAxis::XBottom);
            const QwtInterval y = p->axisInterval(QwtAxis::YLeft);
            if (zoom_.observe(static_cast<int>(r), x.minValue(), x.maxValue(), y.minValue(), y.maxValue()))
                dirty_ = true;
        }
    }
}

bool PlotPanel::rowRange(const Row& row, double x0, double x1, bool whole, double& lo, double& hi) const
{
    bool any = false;
    for (int lane = 0; lane < 2; ++lane) {
        for (std::size_t k = 0; k < row.indices.size(); ++k) {
            double l = 0.0, h = 0.0;
            const auto* series = static_cast<const TraceSeries*>(row.curves[lane][k]->data());
            // The reduced points when there are (a 10 s window: 10 000 samples per signal scanned
            // again otherwise), the buffer's samples when not.
            if (!series->reducedRange(l, h) && !buffers_[lane].range(row.indices[k], x0, x1, whole, l, h)) continue;
            if (!std::isfinite(l) || !std::isfinite(h)) continue;
            lo = any ? std::min(lo, l) : l;
            hi = any ? std::max(hi, h) : h;
            any = true;
        }
        // The reference run is in view too: the comparison needs both whole.
        for (const int k : row.indices) {
            double l = 0.0, h = 0.0;
            if (!referenceRange(lane, k, x0, x1, l, h)) continue;
            lo = any ? std::min(lo, l) : l;
            hi = any ? std::max(hi, h) : h;
            any = true;
        }
    }
    return any;
}

bool PlotPanel::refresh()
{
    if (rows_.empty()) return false;
    detectUserZoom();
    if (!dirty_) return false;
    dirty_ = false;

    const double tLast = std::max(buffers_[0].lastTime(), buffers_[1].lastTime());
    const auto [x0, x1] = zoom_.xRange(tLast, windowSeconds_);
    const bool whole = windowSeconds_ <= 0.0;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        Row& row = rows_[r];
        const int ri = static_cast<int>(r);
        if (!whole) {
            for (int lane = 0; lane < 2; ++lane) {
                const int columns = row.plot[overlay_ ? 0 : lane]->canvas()->width();
                for (QwtPlotCurve* curve : row.curves[lane])
                    static_cast<TraceSeries*>(curve->data())->prepare(x0, x1, columns);
            }
        }
        auto [y0, y1] = zoom_.yRange(ri);
        if (!zoom_.userY(ri)) {
            double lo = 0.0, hi = 0.0;
            if (rowRange(row, x0, x1, whole, lo, hi)) {
                // Keep 0 in view (the target of every row) and leave a margin for the captions.
                lo = std::min(lo, 0.0);
                hi = std::max(hi, 0.0);
                double span = hi - lo;
                if (span < 1e-9) span = std::max(std::abs(hi), 1e-3);
                y0 = lo - 0.08 * span;
                y1 = hi + 0.22 * span;
            } else {
                y0 = -1.0;
                y1 = 1.0;
            }
        }
        for (int c = 0; c < 2; ++c) {
            QwtPlot* p = row.plot[c];
            p->setAxisScale(QwtAxis::XBottom, x0, x1);
            p->setAxisScale(QwtAxis::YLeft, y0, y1);
            // (also for a hidden plot: keeps axisInterval() in step for detectUserZoom())
            p->updateAxes();
        }
        zoom_.setY(ri, y0, y1);
    }
    zoom_.setX(x0, x1);
    // The new tick labels may be wider: the canvases line up again before they are drawn.
    std::vector<std::vector<QwtPlot*>> grid;
    for (const Row& row : rows_) grid.push_back({row.plot[0], row.plot[1]});
    CanvasAligner::align(grid, presentation_ ? 70 : 48);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        for (int c = 0; c < 2; ++c) {
            QwtPlot* p = rows_[r].plot[c];
            if (!p->isVisibleTo(this)) continue;
            p->replot();
            if (zoom_.following() && !zoom_.userY(static_cast<int>(r))) rows_[r].zoomer[c]->setZoomBase(false);
        }
    }
    return true;
}

QList<DashboardCell> PlotPanel::dashboardCells() const
{
    QList<DashboardCell> cells;
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < 2; ++c)
            if (QwtPlot* p = plot(r, c); p && !p->isHidden()) cells.push_back({p, r, overlay_ ? 0 : c});
    return cells;
}

QString PlotPanel::plotName(QwtPlot* p) const
{
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < 2; ++c)
            if (plot(r, c) == p) {
                const QString y = p->axisTitle(QwtAxis::YLeft).text();
                const QString who = overlay_ ? tr("both") : laneName(c);
                return QStringLiteral("%1 (%2)").arg(y.isEmpty() ? tr("row %1").arg(r + 1) : y, who);
            }
    return tr("plot");
}

std::size_t PlotPanel::curvePoints(int row, int lane) const
{
    if (row < 0 || row >= rowCount() || rows_[row].curves[lane].empty()) return 0;
    // The samples behind the curve, not the reduced points a frame draws.
    const QwtPlotCurve* c = rows_[row].curves[lane].front();
    return c->plot() ? static_cast<const TraceSeries*>(c->data())->sourceSize() : 0;
}

QwtPlot* PlotPanel::plot(int row, int column) const
{
    if (row < 0 || row >= rowCount() || column < 0 || column > 1) return nullptr;
    return rows_[row].plot[column];
}

}  // namespace hsmc::ui
