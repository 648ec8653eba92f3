// SPDX-License-Identifier: MIT
// PlotPanel's look: fonts, pens, legends and captions for the normal and the presentation mode,
// and y-axis titles that fit their row.
#include "PlotPanel.h"

#include "widgets/PlotStyle.h"

#include <QEvent>
#include <QFontMetrics>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_textlabel.h>
#include <qwt_text.h>

namespace hsmc::ui {

bool PlotPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Resize)
        if (auto* plot = qobject_cast<QwtPlot*>(watched->parent())) fitAxisTitle(plot);
    return QWidget::eventFilter(watched, event);
}

void PlotPanel::fitAxisTitle(QwtPlot* plot)
{
    const QString full = plot->property("hsmcYTitle").toString();
    if (full.isEmpty()) return;
    QwtText title = plot->axisTitle(QwtAxis::YLeft);
    const bool fits = QFontMetrics(title.font()).horizontalAdvance(full) + 8 <= plot->canvas()->height();
    const QString want = fits ? full : QString(full).replace(QStringLiteral(" ("), QStringLiteral("\n("));
    if (title.text() == want) return;
    title.setText(want);
    plot->setAxisTitle(QwtAxis::YLeft, title);
}

void PlotPanel::applyStyle()
{
    // On a projector every plot text takes the application font, which presentation mode enlarges.
    QFont axisFont = font();
    if (!presentation_) axisFont.setPointSizeF(8.5);
    QFont titleFont = axisFont;
    titleFont.setBold(false);
    if (!presentation_) titleFont.setPointSizeF(9.0);
    const std::vector<core::SignalInfo>& catalog = buffers_[0].catalog();
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        Row& row = rows_[r];
        // On a projector the canvases are narrow: the caption keeps its symbol ("x1 = q1 − π/2"), the
        // words in brackets are in the tooltip of the normal layout.
        QString caption = specs_[r].caption;
        if (const qsizetype cut = caption.indexOf(QStringLiteral(" (")); presentation_ && cut > 0)
            caption.truncate(cut);
        for (int lane = 0; lane < 2; ++lane) {
            int nth = 0;  // the row's curves that are not surfaces s_i, in order
            for (std::size_t k = 0; k < row.curves[lane].size(); ++k) {
                const core::SignalInfo& s = catalog[static_cast<std::size_t>(row.indices[k])];
                // The default surfaces row (s_i dashed, S_n solid) keeps its look; S_n is its first.
                const int position = s.kind == core::SignalKind::Surface ? 0 : nth++;
                row.curves[lane][k]->setPen(signalPen(s, laneColour(lane), presentation_, position));
            }
        }
        for (QwtPlot* p : row.plot) {
            for (QwtAxisId axis : {QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::XBottom)}) {
                p->setAxisFont(axis, axisFont);
                QwtText title = p->axisTitle(axis);
                title.setFont(titleFont);
                p->setAxisTitle(axis, title);
            }
            fitAxisTitle(p);
            for (QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotLegend)) {
                auto* legend = static_cast<QwtPlotLegendItem*>(item);
                legend->setFont(axisFont);
                // Bottom right on a projector, clear of the caption (top left) on a narrow canvas.
                legend->setAlignmentInCanvas(Qt::AlignRight | (presentation_ ? Qt::AlignBottom : Qt::AlignTop));
            }
            for (QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotTextLabel)) {
                auto* label = static_cast<QwtPlotTextLabel*>(item);
                QwtText t = label->text();
                t.setText(caption);
                t.setFont(titleFont);
                label->setText(t);
            }
        }
    }
    styleGhosts();
    QFont markFont = axisFont;  // as large as the axes on a projector
    if (!presentation_) markFont.setPointSizeF(8.0);
    marks_.setLabelFont(markFont);
    updateHeaders();
    dirty_ = true;
}

}  // namespace hsmc::ui
