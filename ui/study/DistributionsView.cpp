// SPDX-License-Identifier: MIT
#include "DistributionsView.h"

#include "QtText.h"

#include "StudyText.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"

#include <qwt_column_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_histogram.h>
#include <qwt_samples.h>
#include <qwt_text.h>

#include <QHBoxLayout>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
constexpr int kBins = 24;
}

DistributionsView::DistributionsView(QWidget* parent) : QWidget(parent)
{
    auto* h = new QHBoxLayout(this);
    h->setContentsMargins(0, 0, 0, 0);
    for (int w = 0; w < 2; ++w) {
        auto* p = new QwtPlot;
        p->setObjectName(w == 0 ? QStringLiteral("settlingHistogram") : QStringLiteral("rmsUHistogram"));
        p->setCanvasBackground(Qt::white);
        p->insertLegend(new QwtLegend, QwtPlot::TopLegend);
        p->setAxisTitle(QwtPlot::yLeft, tr("runs"));
        p->setMinimumSize(260, 200);
        for (int lane = 0; lane < 2; ++lane) {
            auto* hist = new QwtPlotHistogram;
            hist->setStyle(QwtPlotHistogram::Columns);
            hist->attach(p);
            hist_[static_cast<std::size_t>(w)][static_cast<std::size_t>(lane)] = hist;
        }
        plots_[static_cast<std::size_t>(w)] = p;
        h->addWidget(p, 1);
    }
}

QwtPlotHistogram* DistributionsView::histogram(int which, int lane) const
{
    return hist_[static_cast<std::size_t>(which)][static_cast<std::size_t>(lane)];
}

void DistributionsView::setStudy(const core::StudySpec& spec)
{
    spec_ = spec;
    for (std::size_t w = 0; w < 2; ++w) {
        const QString unit = io::qs(core::metricUnit(kMetrics[w]));
        const QString label = io::qs(core::metricLabel(kMetrics[w]));
        plots_[w]->setAxisTitle(QwtPlot::xBottom, unit.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit));
        for (std::size_t lane = 0; lane < 2 && lane < spec.base.lanes.size(); ++lane) {
            const core::ControllerKind& kind = laneKind(spec.base, lane);
            QColor fill = palette::laneColour(kind);
            QColor edge = fill;
            fill.setAlpha(110);  // overlaid: each controller shows through the other
            auto* symbol = new QwtColumnSymbol(QwtColumnSymbol::Box);
            symbol->setPalette(QPalette(fill));
            symbol->setFrameStyle(QwtColumnSymbol::Plain);
            symbol->setLineWidth(1);
            hist_[w][lane]->setSymbol(symbol);
            hist_[w][lane]->setBrush(fill);
            hist_[w][lane]->setPen(QPen(edge, 1.5));
            hist_[w][lane]->setTitle(laneName(kind));
        }
    }
    setResults({});
}

void DistributionsView::setResults(const std::vector<core::CellResult>& results)
{
    for (std::size_t w = 0; w < 2; ++w) {
        std::array<std::vector<double>, 2> values;
        std::array<std::size_t, 2> missing{0, 0};
        for (const core::CellResult& c : results)
            for (std::size_t lane = 0; lane < 2 && lane < c.lanes.size(); ++lane) {
                const double v = core::metricValue(c.lanes[lane], kMetrics[w]);
                if (std::isfinite(v))
                    values[lane].push_back(v);
                else
                    ++missing[lane];
            }
        // One set of bins for both controllers, so their bars line up.
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& v : values)
            for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
        if (!(hi > lo)) hi = lo + 1.0;
        const double width = (hi - lo) / kBins;
        for (std::size_t lane = 0; lane < 2; ++lane) {
            QVector<QwtIntervalSample> bins;
            if (!values[lane].empty()) {
                std::vector<double> count(kBins, 0.0);
                for (double x : values[lane])
                    count[std::min<std::size_t>(kBins - 1, static_cast<std::size_t>((x - lo) / width))] += 1.0;
                for (int b = 0; b < kBins; ++b)
                    bins.append(QwtIntervalSample(count[b], lo + b * width, lo + (b + 1) * width));
            }
            hist_[w][lane]->setSamples(bins);
        }
        QString footer;
        if (missing[0] + missing[1] > 0 && spec_.base.lanes.size() >= 2)
            footer = tr("no value (never settled, or stopped early): %1 %2, %3 %4")
                         .arg(laneName(laneKind(spec_.base, 0)))
                         .arg(missing[0])
                         .arg(laneName(laneKind(spec_.base, 1)))
                         .arg(missing[1]);
        plots_[w]->setFooter(footer);
        plots_[w]->setTitle(io::qs(core::metricLabel(kMetrics[w])));
        plots_[w]->replot();
    }
}

}  // namespace hsmc::ui
