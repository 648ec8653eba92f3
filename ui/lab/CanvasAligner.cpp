// SPDX-License-Identifier: MIT
#include "CanvasAligner.h"

#include <qwt_plot.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>

#include <QWidget>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
// The y axis' width as Qwt lays it out (QwtScaleWidget::dimForLength), with its tick labels
// given `extent` px.
int axisWidth(const QwtScaleWidget* w, double extent)
{
    auto* sd = const_cast<QwtScaleDraw*>(w->scaleDraw());
    const double keep = sd->minimumExtent();
    sd->setMinimumExtent(extent);
    const int dim = w->dimForLength(std::max(1, w->height()), w->font());
    sd->setMinimumExtent(keep);
    return dim;
}
}  // namespace

void CanvasAligner::showTimeAxis(QwtPlot* plot, bool shown)
{
    plot->setAxisVisible(QwtAxis::XBottom, true);
    QwtScaleDraw* sd = plot->axisScaleDraw(QwtAxis::XBottom);
    sd->enableComponent(QwtAbstractScaleDraw::Backbone, shown);
    sd->enableComponent(QwtAbstractScaleDraw::Ticks, shown);
    sd->enableComponent(QwtAbstractScaleDraw::Labels, shown);
    QwtScaleWidget* w = plot->axisWidget(QwtAxis::XBottom);
    w->setMargin(shown ? 2 : 0);
    w->setSpacing(shown ? 2 : 0);
    if (!shown) plot->setAxisTitle(QwtAxis::XBottom, QString());
}

bool CanvasAligner::align(const std::vector<std::vector<QwtPlot*>>& rows, int floorExtent)
{
    std::vector<QwtPlot*> plots;
    for (const auto& row : rows)
        for (QwtPlot* p : row)
            if (p && !p->isHidden()) plots.push_back(p);
    if (plots.empty()) return false;

    // Left axes: the widest tick labels plus the title decide one width for all.
    int width = 0;
    for (QwtPlot* p : plots) {
        const QwtScaleWidget* w = p->axisWidget(QwtAxis::YLeft);
        const double labels = std::max<double>(floorExtent, std::ceil(w->scaleDraw()->extent(w->font())));
        width = std::max(width, axisWidth(w, labels));
    }
    bool changed = false;
    for (QwtPlot* p : plots) {
        QwtScaleWidget* w = p->axisWidget(QwtAxis::YLeft);
        QwtScaleDraw* sd = p->axisScaleDraw(QwtAxis::YLeft);
        const double keep = sd->minimumExtent();
        sd->setMinimumExtent(0.0);
        const double labels = std::max<double>(floorExtent, std::ceil(sd->extent(w->font())));
        // dimForLength grows one for one with the extent: the missing pixels go to the labels.
        const double extent = labels + (width - axisWidth(w, labels));
        sd->setMinimumExtent(extent);
        if (extent != keep) changed = true;
    }

    // Time axes: the bottom row's border distances (half its first and last tick label) on every
    // plot, so the canvases end at the same pixels left and right.
    int start = 0, end = 0;
    for (QwtPlot* p : plots) {
        int s = 0, e = 0;
        p->axisScaleDraw(QwtAxis::XBottom)->getBorderDistHint(p->axisWidget(QwtAxis::XBottom)->font(), s, e);
        start = std::max(start, s);
        end = std::max(end, e);
    }
    for (QwtPlot* p : plots) {
        QwtScaleWidget* w = p->axisWidget(QwtAxis::XBottom);
        int s = 0, e = 0;
        w->getMinBorderDist(s, e);
        if (s != start || e != end) {
            w->setMinBorderDist(start, end);
            changed = true;
        }
    }
    if (changed)
        for (QwtPlot* p : plots) p->updateLayout();
    return changed;
}

}  // namespace hsmc::ui
