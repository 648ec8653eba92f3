// SPDX-License-Identifier: MIT
#include "PlotContextMenu.h"

#include "PlotPanel.h"

#include "io/PresetDocument.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPointer>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

#include <algorithm>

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
    for (int r = 0; r < plots_->rowCount(); ++r)
        if (plots_->plot(r, 0) == plot || plots_->plot(r, 1) == plot) addSignalMenus(menu, r);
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

void PlotContextMenu::addSignalMenus(QMenu* menu, int row)
{
    std::vector<std::vector<std::string>> rows;
    for (const PlotRow& r : plots_->rows()) rows.push_back(r.signalIds);
    const std::vector<std::string> mine = rows[static_cast<std::size_t>(row)];
    // Emitted after the menu has closed: the rows it would rebuild include this plot.
    auto choose = [this](std::vector<std::vector<std::string>> next) {
        QMetaObject::invokeMethod(
            this, [this, next] { emit rowsChosen(next); }, Qt::QueuedConnection);
    };
    QMenu* shown = menu->addMenu(tr("Signals in this row"));
    shown->setObjectName(QStringLiteral("rowSignalsMenu"));
    QMenu* add = menu->addMenu(tr("Add a row below with"));
    add->setObjectName(QStringLiteral("addRowMenu"));
    std::string group;
    for (const core::SignalInfo& s : plots_->catalog()) {
        if (!group.empty() && s.group != group) {
            shown->addSeparator();
            add->addSeparator();
        }
        group = s.group;
        const QString text = QStringLiteral("%1 — %2").arg(signalSymbol(s), QString::fromStdString(s.label));
        QAction* a = shown->addAction(text);
        a->setObjectName(QStringLiteral("signal_") + QString::fromStdString(s.id));
        a->setCheckable(true);
        const bool on = std::find(mine.begin(), mine.end(), s.id) != mine.end();
        a->setChecked(on);
        a->setEnabled(!(on && mine.size() == 1));  // a row keeps at least one signal
        connect(a, &QAction::toggled, this, [rows, row, id = s.id, choose](bool checked) mutable {
            std::vector<std::string>& ids = rows[static_cast<std::size_t>(row)];
            if (checked)
                ids.push_back(id);
            else
                ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
            choose(rows);
        });
        QAction* b = add->addAction(text);
        b->setObjectName(QStringLiteral("addRow_") + QString::fromStdString(s.id));
        b->setEnabled(rows.size() < io::kMaxPlotRows);
        connect(b, &QAction::triggered, this, [rows, row, id = s.id, choose]() mutable {
            rows.insert(rows.begin() + row + 1, std::vector<std::string>{id});
            choose(rows);
        });
    }
    QAction* remove = menu->addAction(tr("Remove this row"));
    remove->setObjectName(QStringLiteral("actionRemoveRow"));
    remove->setEnabled(rows.size() > 1);
    connect(remove, &QAction::triggered, this, [rows, row, choose]() mutable {
        rows.erase(rows.begin() + row);
        choose(rows);
    });
    QAction* defaults = menu->addAction(tr("Default rows"));
    defaults->setObjectName(QStringLiteral("actionDefaultRows"));
    connect(defaults, &QAction::triggered, this, [choose] { choose({}); });
    menu->addSeparator();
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
