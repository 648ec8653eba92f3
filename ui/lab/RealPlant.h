// SPDX-License-Identifier: MIT
#pragma once
// RealPlant: the lab's real plant — the "Real plant" tab of the parameters' dock (TruePlantPanel,
// beside the gains) and the one-click Ideal / Realistic switch (an action in the toolbar, kept in
// presentation mode, and in the panel). The switch puts the true plant of the plant's documented
// realistic preset (resources/presets/*-realistic-*.json) in place of the ideal one, or back,
// leaving the gains as they are; like every edit of the panel it goes through the edit route
// (EditRouter::editTruePlant, EditHistory::applyAsEdit): undoable, recorded in the event log,
// marked on the plots of both controllers. While the plant is not its model the plots get a row of
// d_eff against the bound D (PlotRows' mismatchRow). GUI thread only.
#include "plants/Plant.h"
#include "sim/TruePlant.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QMainWindow;
class QTabWidget;

namespace hsmc::ui {

class EditHistory;
class EditRouter;
class ParameterPanel;
class PlotPanel;
class SimulationBridge;
class TruePlantPanel;

class RealPlant : public QObject {
    Q_OBJECT
public:
    /// Puts the parameters' dock's widget and the Real plant panel in two tabs of that dock; builds
    /// the switch's action.
    RealPlant(QMainWindow* window, SimulationBridge* bridge, QDockWidget* parameters);
    /// Connects the panel and the switch to the edit route (after LabTuning: it chains its "held"
    /// tests); params shows the true c_i0 badges, plots mark a drag once.
    void wire(EditRouter* router, EditHistory* history, ParameterPanel* params, PlotPanel* plots);
    /// A scenario was loaded on this plant (the nominal model).
    void loaded(std::shared_ptr<const core::Plant> plant);

    /// The true plant of the plant's built-in realistic preset, or nullopt when it has none.
    [[nodiscard]] static std::optional<core::TruePlant> realisticFor(const std::string& plantId);

    [[nodiscard]] QAction* realisticAction() const { return realistic_; }
    [[nodiscard]] TruePlantPanel* panel() const { return panel_; }
    /// Brings the Real plant tab to the front.
    void showTab();

private:
    void switchTo(bool realistic);
    void show();

    SimulationBridge* bridge_;
    EditHistory* history_ = nullptr;
    ParameterPanel* params_ = nullptr;
    PlotPanel* plots_ = nullptr;
    std::shared_ptr<const core::Plant> plant_;
    TruePlantPanel* panel_;
    QTabWidget* tabs_;
    QAction* realistic_;
    std::optional<core::TruePlant> preset_;
};

}  // namespace hsmc::ui
