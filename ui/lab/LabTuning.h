// SPDX-License-Identifier: MIT
#pragma once
// LabTuning: safe live tuning in the lab window — the undo history of every edit (EditHistory),
// the last settings each lane stayed upright with (UprightKeeper), and the banner that explains
// a stop over the lane that failed (FailureBanner, StopCauses) with its "Restore the last
// settings that stayed upright" (an undoable edit, then a reset and a run). The window builds it
// once, before its first load, and tells it of each load (loaded()). GUI thread only.
#include "sim/Scenario.h"

#include <QObject>
#include <QString>

#include <functional>

namespace hsmc::ui {

class EditHistory;
class EditRouter;
class FailureBanner;
class FuzzyEditor;
class LabWindow;
class ParameterPanel;
class PlotPanel;
class SimulationBridge;
class UprightKeeper;

class LabTuning : public QObject {
    Q_OBJECT
public:
    struct Parts {
        SimulationBridge* bridge;
        EditRouter* router;
        ParameterPanel* parameters;
        FuzzyEditor* fuzzy;
        PlotPanel* plots;
        LabWindow* host;  ///< the window: the actions' shortcuts, the menus, the loader
    };
    /// run: starts the run as the window's Run does (after a restore). A QMainWindow host gets
    /// the Edit menu (Undo, Redo, Revert to preset) and Revert in its File menu; its
    /// loadScenario() is what an undone load calls.
    LabTuning(const Parts& parts, std::function<void()> run);

    /// A load replaced `before` (LabWindow::loadScenario): undoable.
    void loaded(const core::Scenario& before);
    /// Restores the last upright settings of every lane that has some (undoable), resets, runs.
    void restoreUpright();

    [[nodiscard]] EditHistory* history() const { return history_; }
    [[nodiscard]] UprightKeeper* upright() const { return keeper_; }
    [[nodiscard]] FailureBanner* banner() const { return banner_; }

private:
    void stopped(const QString& message);

    Parts parts_;
    std::function<void()> run_;
    EditHistory* history_;
    UprightKeeper* keeper_;
    FailureBanner* banner_;
};

}  // namespace hsmc::ui
