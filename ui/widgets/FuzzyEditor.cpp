// SPDX-License-Identifier: MIT
#include "FuzzyEditor.h"

#include "FuzzyFileActions.h"
#include "Palette.h"
#include "PlotStyle.h"
#include "control/FuzzyGain.h"
#include "control/SlidingModeController.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
constexpr double kAxisZ = 1.3;      // the membership plot spans ±1.3 in z (a margin past ±1)
constexpr int kCurveSamples = 208;  // switching-curve resolution (the kinks are added exactly)
constexpr double kGrabPx = 14.0;    // how close (px) a press must be to a handle to grab it
QString defaultHint()
{
    return QObject::tr("Drag a ◆ sideways to move that set's peak; the curve on the right follows.");
}

QString setName(int j)
{
    return QString(QChar('A' + j));
}

// The fuzzy block is HRFSMC's: its curves take that controller's colour.
QColor fuzzyColour()
{
    return palette::laneColour(core::controllerKind("hrfsmc"));
}

QwtText axisTitle(const QString& text)
{
    QwtText t(text);
    QFont f = t.font();
    f.setBold(false);
    f.setPointSizeF(f.pointSizeF() * 1.05);
    t.setFont(f);
    return t;
}

QwtText plotTitle(const QString& text)
{
    QwtText t(text);
    QFont f = QApplication::font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * 1.1);
    t.setFont(f);
    return t;
}
}  // namespace

FuzzyEditor::FuzzyEditor(QWidget* parent) : QWidget(parent)
{
    memberPlot_ = new QwtPlot(this);
    switchPlot_ = new QwtPlot(this);
    buildMembershipPlot();
    buildSwitchingPlot();

    hint_ = new QLabel(defaultHint(), this);
    hint_->setWordWrap(true);

    // Output centres: one spin box per rule "if S_n is X then eta is X", labelled by the set.
    auto* centres = new QGridLayout;
    centres->setHorizontalSpacing(4);
    auto* caption = new QLabel(tr("Output centres y<sub>j</sub>:"), this);
    caption->setToolTip(tr("Rule j: if S_n is set j then eta is y_j (times k1)."));
    centres->addWidget(caption, 1, 0);
    for (int j = 0; j < core::kFuzzySets; ++j) {
        auto* name = new QLabel(QStringLiteral("<b>%1</b>").arg(setName(j)), this);
        name->setAlignment(Qt::AlignCenter);
        QPalette pal = name->palette();
        pal.setColor(QPalette::WindowText, palette::fuzzySet(j));
        name->setPalette(pal);
        centres->addWidget(name, 0, j + 1);
        auto* box = new QDoubleSpinBox(this);
        box->setObjectName(QStringLiteral("centre%1").arg(setName(j)));
        box->setRange(0.0, 5.0);  // eta must stay >= 0: a negative gain would push away from S = 0
        box->setDecimals(3);
        box->setSingleStep(0.05);
        box->setKeyboardTracking(false);  // typing "0.5" should not apply "0" on the way
        box->setToolTip(tr("y_%1: output centre of rule %2 (dimensionless; eta = k1 · weighted mean of y)")
                            .arg(j + 1)
                            .arg(setName(j)));
        centres->addWidget(box, 1, j + 1);
        centreBoxes_[j] = box;
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, j](double v) {
            if (updating_) return;
            f_.centres[j] = v;
            refreshSwitching();
            switchPlot_->replot();
            emit paramsEdited(f_);
        });
    }

    auto* left = new QVBoxLayout;
    left->addWidget(memberPlot_, 1);
    left->addWidget(hint_);
    left->addLayout(centres);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    auto* right = new QVBoxLayout;  // the curve, and Export… / Import… (.fis, .fll) under it
    right->addWidget(switchPlot_, 1);
    right->addWidget(files_ = new FuzzyFileActions(this));
    layout->addLayout(right, 1);

    setParams(core::FuzzyParams{}, 1.0);
}

void FuzzyEditor::buildMembershipPlot()
{
    stylePlot(memberPlot_, PlotLook{});
    memberPlot_->setTitle(plotTitle(tr("Input memberships A…G")));
    memberPlot_->setAxisTitle(QwtPlot::xBottom, axisTitle(tr("z = Sₙ / S_scale")));
    memberPlot_->setAxisTitle(QwtPlot::yLeft, axisTitle(tr("membership μ")));
    memberPlot_->setAxisScale(QwtPlot::yLeft, 0.0, 1.28, 0.25);

    for (int j = 0; j < core::kFuzzySets; ++j) {
        auto* curve = new QwtPlotCurve(setName(j));
        curve->setPen(palette::fuzzySet(j), 2.5);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        QColor fill = palette::fuzzySet(j);
        fill.setAlpha(22);
        curve->setBrush(fill);
        curve->setBaseline(0.0);
        curve->attach(memberPlot_);
        setCurves_[j] = curve;

        auto* handle = new QwtPlotMarker;
        QwtText label(setName(j));
        QFont font = label.font();
        font.setBold(true);
        font.setPointSizeF(font.pointSizeF() * 1.2);
        label.setFont(font);
        label.setColor(palette::fuzzySet(j));
        handle->setLabel(label);
        handle->setLabelAlignment(Qt::AlignTop | Qt::AlignHCenter);
        handle->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        handle->setZ(20);
        handle->attach(memberPlot_);
        handles_[j] = handle;
    }

    liveZ_ = new QwtPlotMarker;
    liveZ_->setLineStyle(QwtPlotMarker::VLine);
    liveZ_->setLinePen(fuzzyColour(), 2.0, Qt::DashLine);
    liveZ_->setZ(15);
    liveZ_->attach(memberPlot_);

    memberPlot_->canvas()->installEventFilter(this);
    memberPlot_->canvas()->setMouseTracking(true);  // hover feedback: a resize cursor on handles
}

void FuzzyEditor::buildSwitchingPlot()
{
    stylePlot(switchPlot_, PlotLook{});
    switchPlot_->setTitle(plotTitle(tr("Switching term")));
    switchPlot_->setAxisTitle(QwtPlot::xBottom, axisTitle(tr("sliding surface Sₙ")));
    switchPlot_->setAxisTitle(QwtPlot::yLeft, axisTitle(tr("η(Sₙ)·sgn(Sₙ)")));

    auto* zero = new QwtPlotMarker;
    zero->setLineStyle(QwtPlotMarker::Cross);
    zero->setLinePen(palette::mutedInk(), 1.0);
    zero->setValue(0.0, 0.0);
    zero->attach(switchPlot_);

    satCurve_ = new QwtPlotCurve(tr("k₁·sat(Sₙ/S_scale) (default sets)"));
    satCurve_->setPen(palette::reference(), 2.0, Qt::DashLine);
    satCurve_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    satCurve_->setZ(25);  // above the grid, under the live curve
    satCurve_->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    satCurve_->attach(switchPlot_);

    switchCurve_ = new QwtPlotCurve(tr("η(Sₙ)·sgn(Sₙ) (these sets)"));
    // Round joins: the curve is a polyline of many short segments, and miter joins on a thick
    // antialiased pen leave a beaded edge.
    switchCurve_->setPen(QPen(fuzzyColour(), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    switchCurve_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    switchCurve_->setZ(30);
    switchCurve_->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    switchCurve_->attach(switchPlot_);

    liveLine_ = new QwtPlotMarker;
    liveLine_->setLineStyle(QwtPlotMarker::VLine);
    liveLine_->setLinePen(fuzzyColour(), 1.5, Qt::DashLine);
    liveLine_->setLabelAlignment(Qt::AlignTop | Qt::AlignRight);
    liveLine_->setLabelOrientation(Qt::Horizontal);
    liveLine_->setZ(15);
    liveLine_->attach(switchPlot_);

    livePoint_ = new QwtPlotMarker;
    livePoint_->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(fuzzyColour()), QPen(palette::ink(), 1.5), QSize(13, 13)));
    livePoint_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    livePoint_->setZ(16);
    livePoint_->attach(switchPlot_);

    auto* legend = new QwtLegend;
    switchPlot_->insertLegend(legend, QwtPlot::BottomLegend);
}

void FuzzyEditor::setParams(const core::FuzzyParams& fuzzy, double sScale)
{
    f_ = fuzzy;
    if (std::isfinite(sScale) && sScale > 0.0) sScale_ = sScale;
    zLo_ = std::min(-kAxisZ, f_.peaks.front() - 0.1);
    zHi_ = std::max(kAxisZ, f_.peaks.back() + 0.1);
    dragIndex_ = -1;
    setBlocked(false, -1);
    syncCentreBoxes();
    refreshMemberships();
    refreshSwitching();
    refreshLiveMarker();
    memberPlot_->replot();
    switchPlot_->replot();
}

bool FuzzyEditor::importParams(const core::FuzzyParams& fuzzy, double sScale)
{
    const bool routed = sScale == sScale_ || receivers(SIGNAL(scaleEdited(double))) > 0;
    const bool rescaled = routed && sScale != sScale_;
    setParams(fuzzy, routed ? sScale : sScale_);
    emit paramsEdited(f_);  // what a drag emits: the window routes it to the simulation
    if (rescaled) emit scaleEdited(sScale_);
    return routed;
}

void FuzzyEditor::setLiveSurface(double Sn)
{
    if (!std::isfinite(Sn)) return;
    liveSn_ = Sn;
    // Called every frame while a run is on: when hidden (a tab behind the parameters) only
    // remember the value; when shown, one deferred replot per event-loop pass at most.
    if (!isVisible()) {
        liveDirty_ = true;
        return;
    }
    // In steady state S_n chatters within a pixel: skip the replot when nothing would move.
    const double lo = zLo_ * sScale_, hi = zHi_ * sScale_;
    const double shown = std::clamp(Sn, lo, hi);
    const QPoint px(
        qRound(switchPlot_->canvasMap(QwtPlot::xBottom).transform(shown)),
        qRound(
            switchPlot_->canvasMap(QwtPlot::yLeft).transform(core::FuzzyGain::eta(f_, sScale_, Sn) * core::sgn(Sn))));
    if (px == lastLivePx_) return;
    lastLivePx_ = px;
    refreshLiveMarker();
    scheduleLiveReplot();
}

void FuzzyEditor::scheduleLiveReplot()
{
    if (replotPending_) return;
    replotPending_ = true;
    QTimer::singleShot(0, this, [this] {
        replotPending_ = false;
        memberPlot_->replot();
        switchPlot_->replot();
    });
}

void FuzzyEditor::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (liveDirty_) {
        liveDirty_ = false;
        refreshLiveMarker();
        scheduleLiveReplot();
    }
}

void FuzzyEditor::syncCentreBoxes()
{
    updating_ = true;
    for (int j = 0; j < core::kFuzzySets; ++j) centreBoxes_[j]->setValue(f_.centres[j]);
    updating_ = false;
}

void FuzzyEditor::refreshMemberships()
{
    const auto& p = f_.peaks;
    const int last = core::kFuzzySets - 1;
    memberPlot_->setAxisScale(QwtPlot::xBottom, zMin(), zMax());
    for (int j = 0; j <= last; ++j) {
        // Triangles reach their neighbours' peaks; A and G are shoulders (help: method.md, section 6).
        QPolygonF pts;
        pts << QPointF(j == 0 ? zMin() : p[j - 1], j == 0 ? 1.0 : 0.0) << QPointF(p[j], 1.0)
            << QPointF(j == last ? zMax() : p[j + 1], j == last ? 1.0 : 0.0);
        setCurves_[j]->setSamples(pts);
    }
    refreshHandles();
}

void FuzzyEditor::refreshHandles()
{
    for (int j = 0; j < core::kFuzzySets; ++j) {
        const bool active = j == dragIndex_;
        const QColor pen = active && blocked_ ? palette::warning() : palette::ink();
        const int size = active ? 19 : 15;
        handles_[j]->setSymbol(new QwtSymbol(QwtSymbol::Diamond, QBrush(palette::fuzzySet(j)),
                                             QPen(pen, active && blocked_ ? 3.0 : 1.5), QSize(size, size)));
        handles_[j]->setValue(f_.peaks[j], 1.0);
    }
}

void FuzzyEditor::refreshSwitching()
{
    const double lo = zLo_ * sScale_, hi = zHi_ * sScale_;  // the same z range as the memberships
    // A uniform grid plus the breakpoints themselves (the curve is piecewise linear between
    // them, so the kinks land exactly) and both sides of S = 0, where sgn jumps.
    std::vector<double> s;
    s.reserve(kCurveSamples + 16);
    for (int i = 0; i <= kCurveSamples; ++i) s.push_back(lo + (hi - lo) * i / kCurveSamples);
    for (double pk : f_.peaks) s.push_back(pk * sScale_);
    const double tiny = 1e-9 * sScale_;
    s.push_back(-tiny);
    s.push_back(tiny);
    std::sort(s.begin(), s.end());
    s.erase(std::remove_if(s.begin(), s.end(), [&](double v) { return v == 0.0 || v < lo || v > hi; }), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());

    QPolygonF curve, sat;
    curve.reserve(qsizetype(s.size()));
    double yMax = 0.0;
    for (double S : s) {
        // eta(S_n) already includes k1 (eq. 17).
        const double y = core::FuzzyGain::eta(f_, sScale_, S) * core::sgn(S);
        curve << QPointF(S, y);
        sat << QPointF(S, f_.k1 * core::sat(S / sScale_));
        yMax = std::max(yMax, std::abs(y));
    }
    switchCurve_->setSamples(curve);
    satCurve_->setSamples(sat);
    yMax = std::max({yMax, f_.k1, 1e-12}) * 1.15;
    switchPlot_->setAxisScale(QwtPlot::xBottom, lo, hi);
    switchPlot_->setAxisScale(QwtPlot::yLeft, -yMax, yMax);
    switchPlot_->setTitle(plotTitle(tr("Switching term, k₁ = %1").arg(f_.k1, 0, 'g', 4)));
    lastLivePx_ = QPoint(-1, -1);  // the axes may have moved: the next live update must draw
    refreshLiveMarker();
}

void FuzzyEditor::refreshLiveMarker()
{
    const double lo = zLo_ * sScale_, hi = zHi_ * sScale_;  // the same z range as the memberships
    const double shown = std::clamp(liveSn_, lo, hi);
    liveLine_->setXValue(shown);
    QwtText label(QStringLiteral(" Sₙ = %1 ").arg(liveSn_, 0, 'g', 3));
    label.setColor(palette::ink());
    label.setBackgroundBrush(QColor(255, 255, 255, 210));
    liveLine_->setLabel(label);
    livePoint_->setValue(shown, core::FuzzyGain::eta(f_, sScale_, liveSn_) * core::sgn(liveSn_));
    liveZ_->setXValue(std::clamp(liveSn_ / sScale_, zMin(), zMax()));
}

QPolygonF FuzzyEditor::switchingSamples() const
{
    QPolygonF pts;
    const auto* series = switchCurve_->data();
    pts.reserve(qsizetype(series->size()));
    for (size_t i = 0; i < series->size(); ++i) pts << series->sample(i);
    return pts;
}

QPointF FuzzyEditor::peakHandlePosition(int j) const
{
    const QwtScaleMap xm = memberPlot_->canvasMap(QwtPlot::xBottom);
    const QwtScaleMap ym = memberPlot_->canvasMap(QwtPlot::yLeft);
    return {xm.transform(f_.peaks.at(j)), ym.transform(1.0)};
}

int FuzzyEditor::handleAt(QPointF pos) const
{
    int best = -1;
    double bestD = kGrabPx;
    for (int j = 0; j < core::kFuzzySets; ++j) {
        const QPointF h = peakHandlePosition(j);
        const double dx = std::abs(pos.x() - h.x()), dy = std::abs(pos.y() - h.y());
        // Generous vertically (the label sits above the diamond), strict sideways.
        if (dy <= 2.0 * kGrabPx && dx <= bestD) {
            bestD = dx;
            best = j;
        }
    }
    return best;
}

void FuzzyEditor::setBlocked(bool blocked, int neighbour)
{
    blocked_ = blocked;
    if (blocked && dragIndex_ >= 0) {
        const QString who =
            neighbour >= 0 ? tr("its neighbour %1").arg(setName(neighbour)) : tr("the edge of the plot");
        hint_->setText(tr("<span style='color:%1'><b>%2 stops at %3</b> — the sets must stay in order A…G.</span>")
                           .arg(palette::warning().name(), setName(dragIndex_), who));
    } else if (dragIndex_ >= 0) {
        hint_->setText(tr("Peak %1 at z = %2").arg(setName(dragIndex_)).arg(f_.peaks[dragIndex_], 0, 'f', 3));
    } else {
        hint_->setText(defaultHint());
    }
}

void FuzzyEditor::dragTo(double canvasX)
{
    const int j = dragIndex_;
    const int last = core::kFuzzySets - 1;
    const double wanted = memberPlot_->canvasMap(QwtPlot::xBottom).invTransform(canvasX);
    // A peak keeps kMinPeakGap from each neighbour: the sets never swap, and the triangle
    // between them never collapses to zero width (the defuzzifier divides by it).
    const double lo = j > 0 ? f_.peaks[j - 1] + kMinPeakGap : zMin();
    const double hi = j < last ? f_.peaks[j + 1] - kMinPeakGap : zMax();
    double v = std::round(wanted * 1000.0) / 1000.0;  // tidy numbers in presets and tooltips
    v = std::clamp(v, lo, hi);
    const bool hitLow = wanted<lo, hitHigh = wanted> hi;
    const int neighbour = hitLow ? (j > 0 ? j - 1 : -1) : (hitHigh ? (j < last ? j + 1 : -1) : -1);
    const bool changed = v != f_.peaks[j];
    f_.peaks[j] = v;
    setBlocked(hitLow || hitHigh, neighbour);
    refreshMemberships();
    memberPlot_->replot();
    if (changed) {
        refreshSwitching();
        switchPlot_->replot();
        emit paramsEdited(f_);
    }
}

bool FuzzyEditor::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != memberPlot_->canvas()) return QWidget::eventFilter(watched, event);
    auto* canvas = memberPlot_->canvas();
    switch (event->type()) {
        case QEvent::MouseButtonPress: {
            auto* me = static_cast<QMouseEvent*>(event);
            if (me->button() != Qt::LeftButton) break;
            dragIndex_ = handleAt(me->position());
            if (dragIndex_ < 0) break;
            canvas->setCursor(Qt::SizeHorCursor);
            setBlocked(false, -1);
            refreshHandles();
            memberPlot_->replot();
            return true;
        }
        case QEvent::MouseMove: {
            auto* me = static_cast<QMouseEvent*>(event);
            // The drag state is ours, not the event's buttons(): it survives synthetic events and
            // a release delivered elsewhere ends it in the release case below.
            if (dragIndex_ >= 0) {
                dragTo(me->position().x());
                return true;
            }
            canvas->setCursor(handleAt(me->position()) >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
            break;
        }
        case QEvent::MouseButtonRelease:
            if (dragIndex_ >= 0) {
                dragIndex_ = -1;
                setBlocked(false, -1);
                refreshHandles();
                memberPlot_->replot();
                emit dragFinished();
                return true;
            }
            break;
        default:
            break;
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace hsmc::ui
