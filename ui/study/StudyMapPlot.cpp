// SPDX-License-Identifier: MIT
#include "StudyMapPlot.h"

#include "QtText.h"

#include "StudyRaster.h"

#include "Palette.h"
#include "PlotStyle.h"

#include "control/ControllerKind.h"

#include <qwt_color_map.h>
#include <qwt_interval.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QTimer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace hsmc::ui {

namespace {

// ≤ 30 Hz: a study delivers cells far faster than a screen can show them.
constexpr int kFrameMs = 33;

using io::qs;

// Perceptually even, readable in grey: matplotlib's viridis, which students know from papers.
QwtLinearColorMap* sequentialMap()
{
    auto* map = new QwtLinearColorMap(QColor(0x44, 0x01, 0x54), QColor(0xfd, 0xe7, 0x25));
    map->addColorStop(0.25, QColor(0x3b, 0x52, 0x8b));
    map->addColorStop(0.5, QColor(0x21, 0x91, 0x8c));
    map->addColorStop(0.75, QColor(0x5e, 0xc9, 0x62));
    return map;
}

// Failure red, success green: a success map has only these two values (a mean in between on a
// coarse preview never occurs: a cell is one run).
QwtLinearColorMap* successMap()
{
    return new QwtLinearColorMap(QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c));
}

// Blue below zero, white at zero, red above: the range is kept symmetric, so white is "no difference".
QwtLinearColorMap* divergingMap()
{
    auto* map = new QwtLinearColorMap(QColor(0x21, 0x66, 0xac), QColor(0xb2, 0x18, 0x2b));
    map->addColorStop(0.25, QColor(0x92, 0xc5, 0xde));
    map->addColorStop(0.5, Qt::white);
    map->addColorStop(0.75, QColor(0xf4, 0xa5, 0x82));
    return map;
}

QString variableTitle(const core::StudySpec& spec, const std::string& name)
{
    const auto info = core::studyVariable(spec.base.plant, name);
    if (!info) return qs(name);
    const QString label = qs(info->label);
    return info->unit.empty() ? label : label + " [" + qs(info->unit) + "]";
}

// The points of axis a as the cells have them (core::cellValues), so a cell is drawn where it was run.
std::vector<double> axisPoints(const core::StudySpec& s, std::size_t a)
{
    const std::size_t nx = static_cast<std::size_t>(std::max(s.axes[0].points, 1));
    std::vector<double> v(static_cast<std::size_t>(std::max(s.axes[a].points, 1)));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = core::cellValues(s, a == 0 ? i : i * nx).at(a);
    return v;
}

}  // namespace

struct StudyMapPlot::Private {
    core::StudySpec spec;
    int lane = 0;
    core::StudyMetric metric = core::StudyMetric::SettlingTime;
    std::map<std::size_t, core::CellResult> results;
    std::optional<std::pair<double, double>> colourRange;
    StudyRaster* raster = nullptr;  // owned by the spectrogram
    QwtPlotSpectrogram* spectrogram = nullptr;
    QwtPlotMarker* nominal = nullptr;
    std::vector<QwtPlotMarker*> guides;
    QTimer frame;
    bool oneD = false;

    // The shown value of a cell: the lane's metric, or lane 1 − lane 0; NaN when not known.
    double valueOf(const core::CellResult& c) const
    {
        auto of = [&](std::size_t l) {
            return l < c.lanes.size() ? core::metricValue(c.lanes[l], metric)
                                      : std::numeric_limits<double>::quiet_NaN();
        };
        if (lane < 0) return of(1) - of(0);
        return of(static_cast<std::size_t>(lane));
    }
};

StudyMapPlot::StudyMapPlot(QWidget* parent) : QwtPlot(parent), d(std::make_unique<Private>())
{
    stylePlot(this, defaultPlotLook())->setZ(5.0);  // the grid lines under the cells would be hidden anyway
    d->spectrogram = new QwtPlotSpectrogram;
    d->spectrogram->setRenderThreadCount(1);  // the raster is read on the GUI thread only
    d->raster = new StudyRaster;
    d->spectrogram->setData(d->raster);
    d->spectrogram->setZ(10.0);
    d->spectrogram->attach(this);

    d->nominal = new QwtPlotMarker(tr("paper's case"));
    d->nominal->setSymbol(new QwtSymbol(QwtSymbol::Cross, QBrush(), QPen(palette::ink(), 2.0), QSize(13, 13)));
    // Marker labels take an explicit font: without one Qwt draws them in whatever font the painter
    // holds, which in an offscreen figure is the (large, bold) title's.
    QwtText paper(tr("paper"));
    paper.setFont(labelFont());
    d->nominal->setLabel(paper);
    d->nominal->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    d->nominal->setZ(30.0);
    d->nominal->attach(this);

    setAxisVisible(QwtAxis::YRight, true);
    axisWidget(QwtAxis::YRight)->setColorBarEnabled(true);
    axisWidget(QwtAxis::YRight)->setColorBarWidth(14);

    d->frame.setSingleShot(true);
    d->frame.setInterval(kFrameMs);
    connect(&d->frame, &QTimer::timeout, this, &StudyMapPlot::refresh);

    auto* picker = new QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, canvas());
    picker->setStateMachine(new QwtPickerClickPointMachine);
    connect(picker, qOverload<const QPointF&>(&QwtPlotPicker::selected), this, &StudyMapPlot::clickedAt);
}

StudyMapPlot::~StudyMapPlot() = default;

QFont StudyMapPlot::labelFont() const
{
    QFont f = font();
    f.setBold(false);
    f.setPointSizeF(f.pointSizeF() * 0.9);
    return f;
}

void StudyMapPlot::setStudy(const core::StudySpec& spec, int lane, core::StudyMetric metric)
{
    d->spec = spec;
    d->lane = lane;
    d->metric = metric;
    d->results.clear();
    rebuild();
}

void StudyMapPlot::setMetric(core::StudyMetric metric)
{
    d->metric = metric;
    d->frame.stop();
    refresh();
}

int StudyMapPlot::lane() const
{
    return d->lane;
}

core::StudyMetric StudyMapPlot::metric() const
{
    return d->metric;
}

void StudyMapPlot::rebuild()
{
    const auto& spec = d->spec;
    const auto& axes = spec.axes;
    d->oneD = axes.size() < 2;
    std::vector<double> x, y;
    if (!axes.empty()) x = axisPoints(spec, 0);
    if (axes.size() > 1) y = axisPoints(spec, 1);
    const bool xLog = !axes.empty() && axes[0].spacing == core::Spacing::Log;
    const bool yLog = axes.size() > 1 && axes[1].spacing == core::Spacing::Log;
    d->raster->setAxes(x, y, xLog, yLog);

    setAxisScaleEngine(QwtAxis::XBottom,
                       xLog ? static_cast<QwtScaleEngine*>(new QwtLogScaleEngine) : new QwtLinearScaleEngine);
    setAxisScaleEngine(QwtAxis::YLeft,
                       yLog ? static_cast<QwtScaleEngine*>(new QwtLogScaleEngine) : new QwtLinearScaleEngine);
    const QwtInterval xi = d->raster->interval(Qt::XAxis);
    const QwtInterval yi = d->raster->interval(Qt::YAxis);
    if (xi.isValid()) setAxisScale(QwtAxis::XBottom, xi.minValue(), xi.maxValue());
    setAxisScale(QwtAxis::YLeft, yi.minValue(), yi.maxValue());
    setAxisTitle(QwtAxis::XBottom, axes.empty() ? QString() : variableTitle(spec, axes[0].name));
    setAxisTitle(QwtAxis::YLeft, d->oneD ? QString() : variableTitle(spec, axes[1].name));
    // A 1-D grid is one row: its y axis has no meaning, so no numbers on it.
    axisScaleDraw(QwtAxis::YLeft)->enableComponent(QwtAbstractScaleDraw::Labels, !d->oneD);
    axisScaleDraw(QwtAxis::YLeft)->enableComponent(QwtAbstractScaleDraw::Ticks, !d->oneD);

    // The nominal point: the paper's value of each axis variable.
    const auto paperOf = [&](std::size_t a) -> std::optional<double> {
        if (a >= axes.size()) return std::nullopt;
        const auto info = core::studyVariable(spec.base.plant, axes[a].name);
        return info ? std::optional<double>(info->paper) : std::nullopt;
    };
    const auto px = paperOf(0);
    const auto py = d->oneD ? std::optional<double>(0.5) : paperOf(1);
    d->nominal->setVisible(px && py);
    if (px && py) d->nominal->setValue(*px, *py);

    for (auto* g : d->guides) {
        g->detach();
        delete g;
    }
    d->guides.clear();
    if (!axes.empty()) {
        for (const auto& guide : core::studyGuides(spec)) {
            if (guide.axis >= axes.size()) continue;
            auto* m = new QwtPlotMarker(qs(guide.label));
            m->setLineStyle(guide.axis == 0 ? QwtPlotMarker::VLine : QwtPlotMarker::HLine);
            m->setLinePen(palette::ink(), 1.5, Qt::DashLine);
            m->setValue(guide.axis == 0 ? guide.value : 0.0, guide.axis == 0 ? 0.0 : guide.value);
            QwtText label(qs(guide.label));
            label.setFont(labelFont());
            label.setColor(palette::ink());
            label.setBackgroundBrush(QColor(255, 255, 255, 200));
            m->setLabel(label);
            m->setLabelAlignment(guide.axis == 0 ? (Qt::AlignRight | Qt::AlignTop)
                                                 : (Qt::AlignRight | Qt::AlignBottom));
            m->setLabelOrientation(guide.axis == 0 ? Qt::Vertical : Qt::Horizontal);
            m->setZ(25.0);
            m->attach(this);
            d->guides.push_back(m);
        }
    }
    d->frame.stop();
    refresh();
}

void StudyMapPlot::addResult(const core::CellResult& cell)
{
    d->results[cell.index] = cell;
    if (!d->frame.isActive()) d->frame.start();
}

void StudyMapPlot::addResults(const std::vector<core::CellResult>& cells)
{
    for (const auto& c : cells) d->results[c.index] = c;
    if (!d->frame.isActive()) d->frame.start();
}

void StudyMapPlot::clearResults()
{
    d->results.clear();
    d->frame.stop();
    refresh();
}

void StudyMapPlot::setColourRange(std::optional<std::pair<double, double>> range)
{
    d->colourRange = range;
    d->frame.stop();
    refresh();
}

std::pair<double, double> StudyMapPlot::dataRange() const
{
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const auto& [index, cell] : d->results) {
        const double v = d->valueOf(cell);
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (!(lo <= hi)) return {0.0, 1.0};
    return {lo, hi};
}

void StudyMapPlot::refreshNow()
{
    d->frame.stop();
    refresh();
}

void StudyMapPlot::refresh()
{
    d->raster->clear();
    for (const auto& [index, cell] : d->results) d->raster->setValue(index, d->valueOf(cell));

    const bool success = d->metric == core::StudyMetric::Success;
    auto [lo, hi] = d->colourRange ? *d->colourRange
                    : success      ? (d->lane < 0 ? std::pair{-1.0, 1.0} : std::pair{0.0, 1.0})
                                   : dataRange();
    if (d->lane < 0) {  // symmetric about 0, so the white middle of the map is "no difference"
        const double m = std::max(std::abs(lo), std::abs(hi));
        lo = -m;
        hi = m;
    }
    if (!(hi > lo)) {  // one value everywhere: the spectrogram draws nothing for an empty range
        const double h = lo != 0.0 ? 0.05 * std::abs(lo) : 0.5;
        lo -= h;
        hi += h;
    }
    d->raster->setZInterval(lo, hi);
    auto makeMap = [&] { return d->lane < 0 ? divergingMap() : success ? successMap() : sequentialMap(); };
    d->spectrogram->setColorMap(makeMap());
    d->spectrogram->invalidateCache();
    axisWidget(QwtAxis::YRight)->setColorMap(QwtInterval(lo, hi), makeMap());
    setAxisScale(QwtAxis::YRight, lo, hi);

    const QString unit = qs(core::metricUnit(d->metric));
    QString metric = qs(core::metricLabel(d->metric));
    if (d->lane < 0) metric = tr("difference in %1").arg(metric);
    setAxisTitle(QwtAxis::YRight, unit.isEmpty() ? metric : metric + " [" + unit + "]");

    const auto& lanes = d->spec.base.lanes;
    auto laneName = [&](std::size_t l) {
        return l < lanes.size() ? qs(core::controllerKind(lanes[l].controller).displayName) : QString();
    };
    setTitle(d->lane < 0 ? laneName(1) + " − " + laneName(0) : laneName(static_cast<std::size_t>(d->lane)));
    replot();
}

std::optional<std::size_t> StudyMapPlot::cellAt(const QPointF& canvasPos) const
{
    return d->raster->cellAt(invTransform(QwtAxis::XBottom, canvasPos.x()),
                             invTransform(QwtAxis::YLeft, canvasPos.y()));
}

double StudyMapPlot::shownValue(std::size_t index) const
{
    return index < d->raster->cells() ? d->raster->valueOf(index) : std::numeric_limits<double>::quiet_NaN();
}

void StudyMapPlot::clickedAt(const QPointF& plotPos)
{
    const auto cell = d->raster->cellAt(plotPos.x(), plotPos.y());
    if (cell && d->results.count(*cell)) emit cellClicked(*cell);
}

}  // namespace hsmc::ui
