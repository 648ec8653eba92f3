// SPDX-License-Identifier: MIT
#include "PlotPanel.h"

#include <QGridLayout>
#include <QLabel>
#include <QPen>

#include <qwt_legend_data.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_series_data.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {

// One channel of a TraceBuffer as Qwt series data, read in place: the recent ring when the panel
// shows the last N seconds, the min/max buckets for the whole run. For the recent window the panel
// calls prepare() before each replot: the 10 000 samples of a 10 s window then reach Qwt as the
// min and max of each pixel column (~2 per column), because mapping every raw point through a
// virtual sample() call was the largest single cost of a frame. The reduced points are used only
// while the plot's x-range is the one they were made for (Qwt reports it through
// setRectOfInterest before it paints); a zoom or pan shows the raw ring until the next frame.
class TraceSeries final : public QwtSeriesData<QPointF> {
public:
    TraceSeries(const TraceBuffer* buffer, Channel channel, const double* window)
        : buffer_(buffer), channel_(channel), window_(window)
    {
    }
    size_t size() const override
    {
        if (reduced()) return points_.size();
        return sourceSize();
    }
    QPointF sample(size_t i) const override
    {
        if (reduced()) return points_[i];
        return whole() ? buffer_->wholePoint(channel_, i) : buffer_->recentPoint(channel_, i);
    }
    // The panel sets the scales itself (no autoscale), so a cheap, conservative rectangle is enough.
    QRectF boundingRect() const override
    {
        if (sourceSize() == 0) return {1.0, 1.0, -2.0, -2.0};  // invalid: nothing to show
        const QPointF first = whole() ? buffer_->wholePoint(channel_, 0) : buffer_->recentPoint(channel_, 0);
        return {first.x(), -1e300, buffer_->lastTime() - first.x(), 2e300};
    }
    void setRectOfInterest(const QRectF& rect) override
    {
        roiX0_ = rect.left();
        roiX1_ = rect.right();
    }
    /// Reduces the recent window over [x0, x1] to `columns` pixel columns (no-op for the whole run
    /// or when there are fewer samples than 4 per column).
    void prepare(double x0, double x1, int columns)
    {
        valid_ = false;
        if (whole() || columns < 1 || buffer_->recentSize() <= 4 * static_cast<std::size_t>(columns)) return;
        buffer_->decimate(channel_, x0, x1, columns, points_);
        x0_ = x0;
        x1_ = x1;
        valid_ = true;
    }
    /// min/max of the reduced points over [x0, x1] — the same as the raw samples' there, since
    /// each column keeps its extremes. False when not reduced or nothing lies there.
    bool reducedRange(double& lo, double& hi) const
    {
        if (!valid_) return false;
        bool any = false;
        for (const QPointF& p : points_) {
            if (p.x() < x0_ || p.x() > x1_) continue;
            lo = any ? std::min(lo, p.y()) : p.y();
            hi = any ? std::max(hi, p.y()) : p.y();
            any = true;
        }
        return any;
    }
    [[nodiscard]] std::size_t sourceSize() const { return whole() ? buffer_->wholeSize() : buffer_->recentSize(); }

private:
    [[nodiscard]] bool whole() const { return *window_ <= 0.0; }
    [[nodiscard]] bool reduced() const
    {
        if (!valid_ || whole()) return false;
        const double tol = 1e-9 * std::max(1.0, std::abs(x1_ - x0_));
        return std::abs(roiX0_ - x0_) <= tol && std::abs(roiX1_ - x1_) <= tol;
    }
    const TraceBuffer* buffer_;
    Channel channel_;
    const double* window_;
    std::vector<QPointF> points_;
    bool valid_ = false;
    double x0_ = 0.0, x1_ = 0.0;
    double roiX0_ = 0.0, roiX1_ = 0.0;
};

QString subscript(int i)
{
    static const QString digits = QStringLiteral("₀₁₂₃₄₅₆₇₈₉");
    return QString(digits[i % 10]);
}

QString shortStateName(int j)
{
    return QStringLiteral("x") + subscript(j + 1);
}

QString channelTitle(Channel c)
{
    switch (c) {
        case Channel::X1:
            return shortStateName(0);
        case Channel::X3:
            return shortStateName(2);
        case Channel::X5:
            return shortStateName(4);
        case Channel::U:
            return QStringLiteral("u");
        case Channel::S1:
            return QStringLiteral("s") + subscript(1);
        case Channel::S2:
            return QStringLiteral("s") + subscript(2);
        case Channel::S3:
            return QStringLiteral("s") + subscript(3);
        case Channel::Sn:
            return QStringLiteral("Sₙ");
        case Channel::Count:
            break;
    }
    return {};
}

const QColor& laneColour(int lane)
{
    return lane == 0 ? kHrsmcColour : kHrfsmcColour;
}
QString laneName(int lane)
{
    return lane == 0 ? QStringLiteral("HRSMC") : QStringLiteral("HRFSMC");
}

constexpr int kMaxMarks = 200;
constexpr double kMarkMergeSeconds = 0.3;

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent)
{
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
    }
    updateHeaders();
}

PlotPanel::~PlotPanel() = default;

void PlotPanel::updateHeaders()
{
    const int pt = presentation_ ? 16 : 11;
    auto css = [pt](const QColor& c) {
        return QStringLiteral("QLabel { color: %1; font-weight: bold; font-size: %2pt; padding: 2px; }")
            .arg(c.name())
            .arg(pt);
    };
    if (overlay_) {
        header_[0]->setText(QStringLiteral("<span style='color:%1'>HRSMC</span> vs "
                                           "<span style='color:%2'>HRFSMC</span>")
                                .arg(kHrsmcColour.name(), kHrfsmcColour.name()));
        header_[0]->setStyleSheet(css(palette().windowText().color()));
        header_[1]->hide();
    } else {
        header_[0]->setText(QStringLiteral("HRSMC · constant η"));
        header_[0]->setToolTip(tr("Hierarchical robust sliding mode control: constant switching gain η"));
        header_[1]->setText(QStringLiteral("HRFSMC · fuzzy η(Sₙ)"));
        header_[1]->setToolTip(
            tr("Hierarchical robust fuzzy sliding mode control: switching gain η(Sₙ) from the fuzzy block"));
        header_[0]->setStyleSheet(css(kHrsmcColour));
        header_[1]->setStyleSheet(css(kHrfsmcColour));
        header_[1]->show();
    }
}

QwtPlot* PlotPanel::makePlot(int row, int column, const QString& yTitle, const QString& caption)
{
    auto* plot = new QwtPlot(this);
    plot->setObjectName(QStringLiteral("plot_r%1_c%2").arg(row).arg(column));
    plot->setAutoReplot(false);
    plot->setCanvasBackground(Qt::white);
    plot->plotLayout()->setAlignCanvasToScales(true);
    // An explicit minimum overrides Qwt's (which wants ~470 px for the tick labels): the grid must
    // fit a 1366-px laptop beside the docks.
    plot->setMinimumSize(150, 90);
    auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas());
    if (canvas) {
        // Every frame replots every plot, so Qwt's own backing store only costs: a new canvas-sized
        // pixmap per replot (malloc, page faults, fill) and a copy into the window's backing store,
        // which Qt double-buffers already. Without it the canvas paints straight into the window.
        canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, false);
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
        canvas->setPalette(QPalette(QColor(0xbb, 0xbb, 0xbb)));
        canvas->setBackgroundRole(QPalette::Base);
        canvas->setAutoFillBackground(true);
        QPalette pal = canvas->palette();
        pal.setColor(QPalette::Base, Qt::white);
        pal.setColor(QPalette::WindowText, QColor(0xbb, 0xbb, 0xbb));
        canvas->setPalette(pal);
    }
    plot->setAxisTitle(QwtAxis::YLeft, yTitle);
    // The same left-axis width everywhere, so the canvases of a column line up.
    plot->axisScaleDraw(QwtAxis::YLeft)->setMinimumExtent(48);

    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(0xdd, 0xdd, 0xdd), 0.0, Qt::SolidLine);
    grid->enableXMin(false);
    grid->attach(plot);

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

void PlotPanel::setPlant(std::shared_ptr<const core::Plant> plant, double ts)
{
    plant_ = std::move(plant);
    ts_ = ts;
    for (Row& r : rows_) {
        for (QwtPlot* p : r.plot) {
            grid_->removeWidget(p);
            delete p;  // owns its curves, markers, zoomer, panner and magnifier
        }
    }
    rows_.clear();
    marks_.clear();
    for (TraceBuffer& b : buffers_) {
        b.configure(windowSeconds_ > 0 ? windowSeconds_ : 10.0, ts_);
        b.clear();
    }
    frozenX_ = false;
    scalesSet_ = false;
    if (!plant_) return;

    const int n = plant_->subsystems();
    positionRows_ = n;
    struct Spec {
        std::vector<Channel> channels;
        QString yTitle, caption;
    };
    std::vector<Spec> specs;
    for (int i = 0; i < n; ++i) {
        const int j = 2 * i;
        specs.push_back({{static_cast<Channel>(i)},
                         QStringLiteral("%1 (%2)").arg(shortStateName(j), QString::fromStdString(plant_->stateUnit(j))),
                         QString::fromStdString(plant_->stateName(j))});
    }
    const QString uUnit =
        QString::fromUtf8(plant_->inputUnit().data(), static_cast<qsizetype>(plant_->inputUnit().size()));
    specs.push_back({{Channel::U},
                     QStringLiteral("u (%1)").arg(uUnit),
                     uUnit == QStringLiteral("N") ? tr("u: force on the cart") : tr("u: torque on joint 1")});
    Spec surf;
    for (int i = 0; i < n; ++i) surf.channels.push_back(static_cast<Channel>(static_cast<int>(Channel::S1) + i));
    surf.channels.push_back(Channel::Sn);
    QString rateUnit = QString::fromStdString(plant_->stateUnit(1));
    for (int i = 1; i < n; ++i)
        if (QString::fromStdString(plant_->stateUnit(2 * i + 1)) != rateUnit) rateUnit = QStringLiteral("SI");
    surf.yTitle = QStringLiteral("s, Sₙ (%1)").arg(rateUnit);
    surf.caption = tr("sliding surfaces");
    specs.push_back(surf);

    rows_.resize(specs.size());
    for (std::size_t r = 0; r < specs.size(); ++r) {
        Row& row = rows_[r];
        row.channels = specs[r].channels;
        for (int c = 0; c < 2; ++c) {
            row.plot[c] = makePlot(static_cast<int>(r), c, specs[r].yTitle, specs[r].caption);
            grid_->addWidget(row.plot[c], static_cast<int>(r) + 1, c);
            grid_->setRowStretch(static_cast<int>(r) + 1, 1);
            const bool last = r + 1 == specs.size();
            row.plot[c]->setAxisVisible(QwtAxis::XBottom, last);
            if (last) row.plot[c]->setAxisTitle(QwtAxis::XBottom, tr("t (s)"));
        }
        for (int lane = 0; lane < 2; ++lane) {
            for (std::size_t k = 0; k < row.channels.size(); ++k) {
                auto* curve = new QwtPlotCurve(channelTitle(row.channels[k]));
                curve->setData(new TraceSeries(&buffers_[lane], row.channels[k], &windowSeconds_));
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
    attachCurves();
    applyStyle();
    dirty_ = true;
}

void PlotPanel::attachCurves()
{
    for (Row& row : rows_) {
        const bool multi = overlay_ || row.channels.size() > 1;
        for (int lane = 0; lane < 2; ++lane) {
            QwtPlot* target = row.plot[overlay_ ? 0 : lane];
            for (std::size_t k = 0; k < row.curves[lane].size(); ++k) {
                QwtPlotCurve* curve = row.curves[lane][k];
                const QString t = channelTitle(row.channels[k]);
                curve->setTitle(overlay_ ? QStringLiteral("%1 %2").arg(laneName(lane), t) : t);
                curve->setItemAttribute(QwtPlotItem::Legend, multi);
                curve->attach(target);
            }
        }
        row.plot[1]->setVisible(!overlay_);
    }
    updateHeaders();
}

void PlotPanel::applyStyle()
{
    // Lines of at most 1 px take the raster engine's cosmetic stroker; wider ones (1.2 px was the
    // old default) go through the general path stroker and, dashed, through QDashStroker — about
    // 2.5× the paint time of a dashboard of 10 000-point curves. So 1 px on screen; thick lines
    // only in presentation mode, where they are needed on a projector.
    const double base = presentation_ ? 2.5 : 1.0;
    QFont axisFont = font();
    axisFont.setPointSizeF(presentation_ ? 13.0 : 8.5);
    QFont titleFont = axisFont;
    titleFont.setBold(false);
    titleFont.setPointSizeF(presentation_ ? 13.0 : 9.0);
    for (Row& row : rows_) {
        for (int lane = 0; lane < 2; ++lane) {
            for (std::size_t k = 0; k < row.curves[lane].size(); ++k) {
                QColor c = laneColour(lane);
                QPen pen(c, base);
                const Channel ch = row.channels[k];
                if (ch >= Channel::S1 && ch <= Channel::S3) {
                    // s_i thinner and lighter so S_n (what the law drives to zero) stands out.
                    c.setAlphaF(0.55f);
                    pen = QPen(c, base * 0.8);
                    static const Qt::PenStyle styles[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
                    pen.setStyle(styles[static_cast<int>(ch) - static_cast<int>(Channel::S1)]);
                } else if (ch == Channel::Sn && presentation_) {
                    pen.setWidthF(base * 1.4);  // on screen S_n stands out by being solid and opaque
                }
                row.curves[lane][k]->setPen(pen);
            }
        }
        for (QwtPlot* p : row.plot) {
            for (QwtAxisId axis : {QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::XBottom)}) {
                p->setAxisFont(axis, axisFont);
                QwtText title = p->axisTitle(axis);
                title.setFont(titleFont);
                p->setAxisTitle(axis, title);
            }
            for (QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotLegend)) {
                auto* legend = static_cast<QwtPlotLegendItem*>(item);
                legend->setFont(axisFont);
            }
            for (QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotTextLabel)) {
                auto* label = static_cast<QwtPlotTextLabel*>(item);
                QwtText t = label->text();
                t.setFont(titleFont);
                label->setText(t);
            }
            p->axisScaleDraw(QwtAxis::YLeft)->setMinimumExtent(presentation_ ? 70 : 48);
        }
    }
    for (const Mark& m : marks_) {
        for (QwtPlotMarker* mk : m.markers) {
            QwtText label = mk->label();
            label.setFont(axisFont);
            mk->setLabel(label);
        }
    }
    updateHeaders();
    dirty_ = true;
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
    attachCurves();
    dirty_ = true;
}

void PlotPanel::setPresentation(bool on)
{
    presentation_ = on;
    applyStyle();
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
    for (Mark& m : marks_)
        for (QwtPlotMarker* mk : m.markers) delete mk;  // detaches itself
    marks_.clear();
    resetZoom();
}

void PlotPanel::addMark(double t, const QString& what)
{
    if (rows_.empty()) return;
    for (auto it = marks_.rbegin(); it != marks_.rend(); ++it) {
        if (it->what == what && std::abs(it->t - t) < kMarkMergeSeconds) {
            it->t = t;
            for (QwtPlotMarker* mk : it->markers) mk->setXValue(t);
            dirty_ = true;
            return;
        }
        if (t - it->t > kMarkMergeSeconds) break;
    }
    if (static_cast<int>(marks_.size()) >= kMaxMarks) {
        for (QwtPlotMarker* mk : marks_.front().markers) delete mk;
        marks_.erase(marks_.begin());
    }
    Mark m{t, what, {}};
    QFont f = font();
    f.setPointSizeF(presentation_ ? 12.0 : 8.0);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        for (QwtPlot* p : rows_[r].plot) {
            auto* mk = new QwtPlotMarker(what);
            mk->setLineStyle(QwtPlotMarker::VLine);
            mk->setLinePen(QColor(0x6a, 0x3d, 0x9a), presentation_ ? 2.0 : 1.0, Qt::DashLine);
            mk->setXValue(t);
            mk->setZ(30);
            if (r == 0) {
                QwtText label(what);
                label.setFont(f);
                label.setColor(QColor(0x6a, 0x3d, 0x9a));
                label.setBackgroundBrush(QColor(255, 255, 255, 220));
                mk->setLabel(label);
                mk->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
                mk->setLabelOrientation(Qt::Horizontal);
            }
            mk->attach(p);
            m.markers.push_back(mk);
        }
    }
    marks_.push_back(std::move(m));
    dirty_ = true;
}

void PlotPanel::resetZoom()
{
    frozenX_ = false;
    for (Row& r : rows_) r.userY = false;
    dirty_ = true;
}

void PlotPanel::detectUserZoom()
{
    // The zoomer, panner and magnifier change a plot's scales directly; anything that differs
    // from what this panel set last frame was the user. Spread it to the other plots.
    auto differs = [](double a0, double a1, double b0, double b1) {
        const double tol = 1e-9 * std::max({1.0, std::abs(b0), std::abs(b1), std::abs(b1 - b0)});
        return std::abs(a0 - b0) > tol || std::abs(a1 - b1) > tol;
    };
    for (Row& row : rows_) {
        for (int c = 0; c < 2; ++c) {
            QwtPlot* p = row.plot[c];
            if (!p->isVisibleTo(this)) continue;
            const QwtInterval x = p->axisInterval(QwtAxis::XBottom);
            const QwtInterval y = p->axisInterval(QwtAxis::YLeft);
            if (differs(x.minValue(), x.maxValue(), lastX0_, lastX1_)) {
                frozenX_ = true;
                frozenX0_ = x.minValue();
                frozenX1_ = x.maxValue();
                dirty_ = true;
            }
            if (differs(y.minValue(), y.maxValue(), row.lastY0, row.lastY1)) {
                row.userY = true;
                row.userY0 = y.minValue();
                row.userY1 = y.maxValue();
                dirty_ = true;
            }
        }
    }
}

bool PlotPanel::refresh()
{
    if (rows_.empty()) return false;
    if (scalesSet_) detectUserZoom();
    if (!dirty_) return false;
    dirty_ = false;

    const double tLast = std::max(buffers_[0].lastTime(), buffers_[1].lastTime());
    double x0, x1;
    if (frozenX_) {
        x0 = frozenX0_;
        x1 = frozenX1_;
    } else if (windowSeconds_ > 0.0) {
        x1 = std::max(tLast, windowSeconds_);
        x0 = x1 - windowSeconds_;
    } else {
        x0 = 0.0;
        x1 = std::max(tLast, 1.0);
    }
    const bool whole = windowSeconds_ <= 0.0;
    for (Row& row : rows_) {
        if (!whole) {
            for (int lane = 0; lane < 2; ++lane) {
                const int columns = row.plot[overlay_ ? 0 : lane]->canvas()->width();
                for (QwtPlotCurve* curve : row.curves[lane])
                    static_cast<TraceSeries*>(curve->data())->prepare(x0, x1, columns);
            }
        }
        double y0 = row.lastY0, y1 = row.lastY1;
        if (row.userY) {
            y0 = row.userY0;
            y1 = row.userY1;
        } else {
            bool any = false;
            double lo = 0.0, hi = 0.0;
            for (int lane = 0; lane < 2; ++lane) {
                for (std::size_t k = 0; k < row.channels.size(); ++k) {
                    double l = 0.0, h = 0.0;
                    const auto* series = static_cast<const TraceSeries*>(row.curves[lane][k]->data());
                    // The reduced points when there are (a 10 s window: 10 000 samples per channel
                    // scanned again otherwise), the buffer's samples when not.
                    if (!series->reducedRange(l, h) && !buffers_[lane].range(row.channels[k], x0, x1, whole, l, h))
                        continue;
                    if (!std::isfinite(l) || !std::isfinite(h)) continue;
                    lo = any ? std::min(lo, l) : l;
                    hi = any ? std::max(hi, h) : h;
                    any = true;
                }
            }
            if (any) {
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
            if (!p->isVisibleTo(this)) {
                p->updateAxes();  // keeps axisInterval() in step for detectUserZoom()
                continue;
            }
            p->replot();
            if (!frozenX_ && !row.userY) row.zoomer[c]->setZoomBase(false);
        }
        row.lastY0 = y0;
        row.lastY1 = y1;
    }
    lastX0_ = x0;
    lastX1_ = x1;
    scalesSet_ = true;
    return true;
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
