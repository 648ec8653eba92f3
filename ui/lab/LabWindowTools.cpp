// SPDX-License-Identifier: MIT
// LabWindow's Tools menu: the Robustness and Tune windows, which know the lab only through their
// Hosts; and the lanes' controllers (the parameter panel's LanePicker).
#include "EditHistory.h"
#include "LabActions.h"
#include "LabDocument.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "LanePicker.h"
#include "RobustnessWindow.h"
#include "TuneWindow.h"

#include "control/ControllerKind.h"

#include <QAction>

#include <utility>

namespace hsmc::ui {

RobustnessWindow* LabWindow::showRobustness()
{
    if (!robustness_) {
        RobustnessWindow::Host host;
        host.scenario = [this] { return bridge_->scenario(); };
        // A cell is loaded like a preset: one undoable step (Undo brings the scenario before back).
        host.loadAndRun = [this](const core::Scenario& s, const QString& what, QString* error) {
            if (!loadScenario(s, error)) return false;
            document_->setSource({}, what, tr("A cell of a robustness study"));
            run();
            return true;
        };
        // Through prompts_ at the time of asking, so a test's answers reach this window too.
        host.file = [this](const QString& title, const QString& filter, bool save, const QString& suggestion) {
            return prompts_.file(title, filter, save, suggestion);
        };
        host.warn = [this](const QString& title, const QString& text) { prompts_.warn(title, text); };
        host.help = [this](const QString& page) { showHelp(page); };
        robustness_ = new RobustnessWindow(std::move(host));
        robustness_->setParent(this, Qt::Window);  // its own window, closed with the lab
    }
    robustness_->show();
    robustness_->raise();
    robustness_->activateWindow();
    return robustness_;
}

TuneWindow* LabWindow::showTune()
{
    if (!tune_) {
        TuneWindow::Host host;
        host.scenario = [this] { return bridge_->scenario(); };
        // The tuned gains as one undoable edit, through the same route as Revert to preset.
        host.apply = [this](const core::Scenario& target, const QString& text, QString* error) {
            if (target.plant != bridge_->scenario().plant) {
                if (error) *error = tr("the lab shows another plant now");
                return false;
            }
            tuning_->history()->applyAsEdit(target, text);
            return true;
        };
        host.help = [this](const QString& page) { showHelp(page); };
        tune_ = new TuneWindow(std::move(host));
        tune_->setParent(this, Qt::Window);  // its own window, closed with the lab
    }
    tune_->show();
    tune_->raise();
    tune_->activateWindow();
    return tune_;
}

bool LabWindow::setLaneController(int lane, const QString& controller, QString* error)
{
    const core::Scenario& now = bridge_->scenario();
    const std::string id = controller.toStdString();
    if (lane < 0 || static_cast<std::size_t>(lane) >= now.lanes.size()) {
        if (error) *error = tr("there is no lane %1").arg(lane + 1);
        return false;
    }
    if (!core::findControllerKind(id)) {
        if (error)
            *error = tr("unknown controller '%1' (known: %2)")
                         .arg(controller, QString::fromStdString(core::controllerIdList()));
        return false;
    }
    const std::size_t at = static_cast<std::size_t>(lane);
    if (now.lanes[at].controller == id) return true;
    core::Scenario s = now;
    s.lanes[at] = LanePicker::switched(now.lanes[at], id, core::paperParams(*plant_));
    const bool wasRunning = actions_->run->isChecked();
    // A load (LabTuning names it "lane 1: … → …"): the run starts again with the new controller,
    // and undo loads the scenario before, controller and values.
    if (!loadScenario(s, error)) return false;
    document_->markUnsaved();
    if (wasRunning) run();
    return true;
}

}  // namespace hsmc::ui
