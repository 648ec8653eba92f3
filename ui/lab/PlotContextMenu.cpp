// SPDX-License-Identifier: MIT
#include "PlotContextMenu.h"

#include "PlotPanel.h"

#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPointer>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

namespace hsmc::ui {

PlotContextMenu::PlotContextMenu(PlotPanel* plots, QAction* resetZoom, QWidget* menuParent)
    : QObject(menuParent), plots_(plots), resetZoom_(resetZoom), menuParent_(menuParent)
{
    connect(plots_, &PlotPanel::plotsRebuilt, this, &PlotContextMenu::install);
    install();
}

void PlotContextMenu::install()
{
    for (int r = 0; r < plots_->rowCount(); ++r)
        for (int c = 0; c < 2; ++c)
            if (QwtPlot* p = plots_->plot(r, c)) {
                p->installEventFilter(this);  // after the zoomer's: ours sees the events first
                p->canvas()->installEventFilter(this);
            }
}

QMenu* PlotContextMenu::menuFor(QwtPlot* plot)
{
    auto* menu = new QMenu(menuParent_);
    menu->setObjectName(QStringLiteral("plotMenu"));
    menu->setAttribute(Qt::WA_DeleteOnClose);
    QPointer<QwtPlot> p(plot);
    menu->addAction(tr("Export this plot…"), this,
                    [this, p] {
                        if (p) emit exportPlotRequested(p);
                    })
        ->setObjectName(QStringLiteral("actionExportThisPlot"));
    menu->addAction(tr("Export the dashboard…"), this, &PlotContextMenu::exportDashboardRequested);
    menu->addSeparator();
    if (resetZoom_) menu->addAction(resetZoom_);
    return menu;
}

bool PlotContextMenu::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::MouseButtonPress) {
        auto* me = static_cast<QMouseEvent*>(event);
        if (me->button() == Qt::RightButton && (me->modifiers() & Qt::ControlModifier)) {
            QwtPlot* plot = qobject_cast<QwtPlot*>(watched);
            if (!plot && watched->parent()) plot = qobject_cast<QwtPlot*>(watched->parent());
            if (plot) {
                menuFor(plot)->popup(me->globalPosition().toPoint());
                return true;
            }
        }
    } else if (event->type() == QEvent::ContextMenu) {
        auto* ce = static_cast<QContextMenuEvent*>(event);
        QwtPlot* plot = qobject_cast<QwtPlot*>(watched);
        const bool onCanvas = !plot;
        if (!plot && watched->parent()) plot = qobject_cast<QwtPlot*>(watched->parent());
        if (plot) {
            const bool mouseOnCanvas = ce->reason() == QContextMenuEvent::Mouse &&
                                       (onCanvas || plot->canvas()->geometry().contains(ce->pos()));
            if (!mouseOnCanvas) menuFor(plot)->popup(ce->globalPos());
            return true;  // on the canvas the press already did it (or the zoomer has it)
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace hsmc::ui
