// SPDX-License-Identifier: MIT
#pragma once
// PlotContextMenu: the context menu of every plot of a PlotPanel — the signals its row shows
// (tick or untick any signal of the plant's catalogue; add a row, remove this one, back to the
// default rows), export this plot, export the dashboard, reset the zoom. Plain right click belongs to the zoomer (zoom
// out), so the menu opens on Ctrl+right click, on a right click on the axes or the title, and with the Menu key. It is
// an event filter installed on the panel's plots (again whenever the panel rebuilds them); the entries are requests the
// window routes (rowsChosen, exportPlotRequested, exportDashboardRequested). GUI thread only.
#include <QObject>

#include <string>
#include <vector>

#include <qwt_plot.h>  // complete: QwtPlot* travels in a signal (moc needs the type)

class QAction;
class QMenu;
class QWidget;

namespace hsmc::ui {

class PlotPanel;

class PlotContextMenu : public QObject {
    Q_OBJECT
public:
    /// resetZoom: the window's action, listed in the menu. menus are parented to menuParent.
    PlotContextMenu(PlotPanel* plots, QAction* resetZoom, QWidget* menuParent);

    /// The menu of a plot (deleted when closed); the caller pops it up.
    [[nodiscard]] QMenu* menuFor(QwtPlot* plot);

signals:
    /// The signals of every row as the user chose them, by id (empty: the default rows).
    void rowsChosen(const std::vector<std::vector<std::string>>& rows);
    void exportPlotRequested(QwtPlot* plot);
    void exportDashboardRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void install();
    void addSignalMenus(QMenu* menu, int row);

    PlotPanel* plots_;
    QAction* resetZoom_;
    QWidget* menuParent_;
};

}  // namespace hsmc::ui
