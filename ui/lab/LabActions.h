// SPDX-License-Identifier: MIT
#pragma once
// LabActions: every action of the lab window (each with its object name, shortcut, tooltip and
// status tip) and the menu bar built from them. The actions are added to the host widget, so
// their shortcuts work with the menus closed; what they do is wired by the window (the actions
// themselves know nothing of the simulation or the files). GUI thread only.
#include <QList>
#include <QObject>

#include <qwt_plot.h>  // complete: QwtPlot* travels in a signal (moc needs the type)
#include <QString>

class QAction;
class QActionGroup;
class QKeySequence;
class QMenu;
class QMenuBar;
class QWidget;

namespace hsmc::ui {

class PlotPanel;

class LabActions : public QObject {
    Q_OBJECT
public:
    explicit LabActions(QWidget* host);

    // Simulation
    QAction* run = nullptr;       ///< checkable: Space runs or pauses
    QAction* step = nullptr;      ///< one control sample
    QAction* reset = nullptr;     ///< back to t = 0
    QAction* kick = nullptr;      ///< K: push both plants with the kick settings (KickControl)
    QAction* duration = nullptr;  ///< checkable: stop at the fixed duration
    QAction* faster = nullptr;
    QAction* slower = nullptr;
    QAction* fastest = nullptr;
    QAction* reproduce = nullptr;    ///< the paper's figures in the background
    QAction* robustness = nullptr;   ///< Tools ▸ Robustness study…: the Robustness window
    QAction* tune = nullptr;         ///< Tools ▸ Tune gains…: the Tune window
    QActionGroup* plants = nullptr;  ///< one checkable action per plant, data() = its id
    // View
    QAction* overlay = nullptr;  ///< checkable: both controllers in one plot per row
    QAction* resetZoom = nullptr;
    QAction* presentation = nullptr;    ///< checkable: the projector layout (PresentationMode)
    QAction* keepReference = nullptr;   ///< G: the run so far becomes the reference (ReferenceRun)
    QAction* clearReference = nullptr;  ///< Shift+G
    QAction* autoReference = nullptr;   ///< checkable (on): a reset or a load keeps the run as the reference
    // File
    QAction* open = nullptr;
    QAction* openFromCsv = nullptr;
    QAction* save = nullptr;
    QAction* saveAs = nullptr;
    QAction* exportCsv = nullptr;
    QAction* saveRun = nullptr;  ///< the run as a preset: its starting values and its events
    QAction* exportDashboard = nullptr;
    QAction* quit = nullptr;

    /// Shows the run action as running (Pause) or paused (Run), without triggering it.
    void showRunning(bool running);
    /// Checks the action of a plant id.
    void checkPlant(const QString& plantId);

    /// The menus: File (with the built-in presets and the image export of each visible plot of
    /// plots), Simulation, View (with viewToggles, e.g. the docks'), Tools, Help.
    void buildMenus(QMenuBar* bar, const PlotPanel* plots, const QList<QAction*>& viewToggles);
    /// The Simulation menu, once buildMenus() made it (the window adds the Ideal / Realistic switch).
    QMenu* simulationMenu = nullptr;

signals:
    void presetRequested(const QString& path);  ///< a built-in preset (a ":/presets/…" path)
    void helpRequested(const QString& page);    ///< "method", "parameters", …
    void exportPlotRequested(QwtPlot* plot);    ///< File ▸ Export image ▸ Plot: …

private:
    QAction* make(const QString& name, const QString& text, const QKeySequence& key, const QString& tip);

    QWidget* host_;
};

}  // namespace hsmc::ui
