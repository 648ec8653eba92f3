// SPDX-License-Identifier: MIT
// PlotPanel's reference run (the "ghost" of a run kept for comparison, drawn under the live
// curves) and the choice of the signals of each row.
#include "PlotPanel.h"

#include "widgets/PlotStyle.h"

#include <QRectF>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_series_data.h>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {

// One signal of a reference, read in place (the reference outlives its curves: a new reference
// rebuilds them first).
class ReferenceSeries final : public QwtSeriesData<QPointF> {
public:
    explicit ReferenceSeries(const std::vector<QPointF>* points) : points_(points)
    {
        bool any = false;
        double lo = 0.0, hi = 0.0;
        for (const QPointF& p : *points_) {
            if (!std::isfinite(p.y())) continue;
            lo = any ? std::min(lo, p.y()) : p.y();
            hi = any ? std::max(hi, p.y()) : p.y();
            any = true;
        }
        if (any && !points_->empty())
            rect_ = QRectF(points_->front().x(), lo, points_->back().x() - points_->front().x(), hi - lo);
    }
    size_t size() const override { return points_->size(); }
    QPointF sample(size_t i) const override { return (*points_)[i]; }
    QRectF boundingRect() const override { return rect_; }

private:
    const std::vector<QPointF>* points_;
    QRectF rect_{0.0, 0.0, -1.0, -1.0};  // invalid until there are points
};

}  // namespace

bool PlotPanel::keepReference()
{
    if (buffers_[0].empty() && buffers_[1].empty()) return false;
    for (int lane = 0; lane < 2; ++lane) reference_[lane] = ReferenceTrace::fromBuffer(buffers_[lane]);
    buildGhosts();
    attachCurves();
    styleGhosts();
    dirty_ = true;
    return true;
}

void PlotPanel::clearReference()
{
    if (!hasReference()) return;
    for (ReferenceTrace& r : reference_) r = ReferenceTrace{};
    buildGhosts();
    dirty_ = true;
}

void PlotPanel::buildGhosts()
{
    const std::vector<core::SignalInfo>& catalog = buffers_[0].catalog();
    for (Row& row : rows_) {
        for (int lane = 0; lane < 2; ++lane) {
            for (QwtPlotCurve* c : row.ghosts[lane]) delete c;  // detaches itself
            row.ghosts[lane].clear();
            row.ghostSignals[lane].clear();
            const ReferenceTrace& ref = reference_[lane];
            if (ref.empty()) continue;
            for (const int k : row.indices) {
                const int j = ref.signalIndex(catalog[static_cast<std::size_t>(k)].id);
                if (j < 0) continue;  // a signal the reference run did not have
                auto* curve = new QwtPlotCurve(tr("reference"));
                curve->setData(new ReferenceSeries(&ref.points(j)));
                curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
                curve->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
                curve->setItemAttribute(QwtPlotItem::Legend, false);
                curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
                curve->setZ(10 + lane);  // under the live curves (20, 21) and the zero line's marks
                row.ghosts[lane].push_back(curve);
                row.ghostSignals[lane].push_back(k);
            }
        }
    }
}

void PlotPanel::attachGhosts(Row& row)
{
    for (int lane = 0; lane < 2; ++lane)
        for (QwtPlotCurve* c : row.ghosts[lane]) c->attach(row.plot[overlay_ ? 0 : lane]);
}

void PlotPanel::styleGhosts()
{
    const std::vector<core::SignalInfo>& catalog = buffers_[0].catalog();
    for (Row& row : rows_)
        for (int lane = 0; lane < 2; ++lane)
            for (std::size_t i = 0; i < row.ghosts[lane].size(); ++i) {
                const auto k = static_cast<std::size_t>(row.ghostSignals[lane][i]);
                row.ghosts[lane][i]->setPen(referencePen(catalog[k], laneColour(lane), presentation_));
            }
}

bool PlotPanel::referenceRange(int lane, int signal, double x0, double x1, double& lo, double& hi) const
{
    const ReferenceTrace& ref = reference_[lane];
    if (ref.empty()) return false;
    const int j = ref.signalIndex(buffers_[0].catalog()[static_cast<std::size_t>(signal)].id);
    return j >= 0 && ref.range(j, x0, x1, lo, hi);
}

int PlotPanel::referenceCurves(int row, int lane) const
{
    if (row < 0 || row >= rowCount()) return 0;
    int n = 0;
    for (const QwtPlotCurve* c : rows_[row].ghosts[lane]) n += c->plot() ? 1 : 0;
    return n;
}

std::size_t PlotPanel::referencePoints(int row, int lane) const
{
    if (row < 0 || row >= rowCount()) return 0;
    std::size_t n = 0;
    for (const QwtPlotCurve* c : rows_[row].ghosts[lane])
        if (c->plot()) n += c->dataSize();
    return n;
}

void PlotPanel::chooseRows(const std::vector<std::vector<std::string>>& ids)
{
    if (!plant_) return;
    std::vector<PlotRow> rows;
    for (const std::vector<std::string>& r : ids) {
        PlotRow row = plotRowFor(r, *plant_, catalog());
        if (!row.signalIds.empty()) rows.push_back(std::move(row));
    }
    setRows(rows.empty() ? defaultPlotRows(*plant_) : std::move(rows));
}

std::vector<std::vector<std::string>> PlotPanel::chosenRows() const
{
    std::vector<std::vector<std::string>> ids;
    for (const PlotRow& r : specs_) ids.push_back(r.signalIds);
    if (plant_) {
        std::vector<std::vector<std::string>> defaults;
        for (const PlotRow& r : defaultPlotRows(*plant_)) defaults.push_back(r.signalIds);
        if (ids == defaults) return {};
    }
    return ids;
}

}  // namespace hsmc::ui
