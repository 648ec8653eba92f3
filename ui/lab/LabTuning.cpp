// SPDX-License-Identifier: MIT
#include "LabTuning.h"

#include "EditHistory.h"
#include "EditRouter.h"
#include "FailureBanner.h"
#include "LabWindow.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"
#include "StopCauses.h"
#include "UprightKeeper.h"

#include "widgets/FuzzyEditor.h"

#include "bridge/SimulationBridge.h"
#include "control/ControllerKind.h"
#include "plants/Plant.h"

#include <QMenuBar>

#include <utility>

namespace hsmc::ui {

LabTuning::LabTuning(const Parts& parts, std::function<void()> run)
    : QObject(parts.host),
      parts_(parts),
      run_(std::move(run)),
      history_(new EditHistory(parts.bridge, parts.router, parts.host)),
      keeper_(new UprightKeeper(parts.bridge, this)),
      banner_(new FailureBanner(parts.plots))
{
    history_->setHeld([this](const QString& name) {
        if (name == QStringLiteral("fuzzy")) return parts_.fuzzy->isDragging();
        const ParameterSlider* control = parts_.parameters->control(name);
        return control && control->isHeld();
    });
    // A drag is one edit and one mark, drawn at its release.
    parts.plots->setEditHeld([this] {
        if (parts_.fuzzy->isDragging()) return true;
        for (const ParameterSlider* control : parts_.parameters->controls())
            if (control->isHeld()) return true;
        return false;
    });
    connect(parts.parameters, &ParameterPanel::sliderReleased, parts.plots, &PlotPanel::releaseEdits);
    connect(parts.fuzzy, &FuzzyEditor::dragFinished, parts.plots, &PlotPanel::releaseEdits);
    connect(parts.parameters, &ParameterPanel::sliderReleased, history_, &EditHistory::released);
    connect(parts.fuzzy, &FuzzyEditor::dragFinished, history_, [this] { history_->released(QStringLiteral("fuzzy")); });
    connect(parts.bridge, &SimulationBridge::stopped, this, &LabTuning::stopped);
    connect(parts.bridge, &SimulationBridge::cleared, banner_, &QWidget::hide);
    connect(banner_, &FailureBanner::restoreRequested, this, &LabTuning::restoreUpright);
    history_->setLoader(
        [host = parts.host](const core::Scenario& s, QString* error) { return host->loadScenario(s, error); });
    history_->addToMenus(parts.host->menuBar());
}

void LabTuning::loaded(const core::Scenario& before)
{
    const core::Scenario& now = parts_.bridge->scenario();
    QString what;
    try {
        what = QString::fromStdString(std::string(core::makePlant(now.plant, now.plantParams)->displayName()));
    } catch (const std::exception&) {
        what = QString::fromStdString(now.plant);  // the bridge runs it: cannot fail, but a name is enough
    }
    // Only a lane's controller changed (the lane picker): say which.
    QString text = before.plant == now.plant ? tr("load a preset of %1").arg(what) : tr("switch to %1").arg(what);
    if (before.plant == now.plant && before.lanes.size() == now.lanes.size()) {
        for (std::size_t i = 0; i < now.lanes.size(); ++i)
            if (before.lanes[i].controller != now.lanes[i].controller) {
                const core::ControllerKind* was = core::findControllerKind(before.lanes[i].controller);
                const core::ControllerKind* is = core::findControllerKind(now.lanes[i].controller);
                if (was && is)
                    text = tr("lane %1: %2 → %3")
                               .arg(i + 1)
                               .arg(QString::fromUtf8(was->displayName.data(), qsizetype(was->displayName.size())),
                                    QString::fromUtf8(is->displayName.data(), qsizetype(is->displayName.size())));
            }
    }
    history_->loaded(before, text);
}

void LabTuning::stopped(const QString& message)
{
    const core::Scenario& s = parts_.bridge->scenario();
    const int lane = StopCauses::lane(message, s);
    if (lane < 0) return;  // the duration was reached: nothing failed
    QStringList causes;
    try {
        const auto plant = core::makePlant(s.plant, s.plantParams);
        causes = StopCauses::causes(*plant, parts_.bridge->appliedParams(lane), s.lanes[lane].controller);
    } catch (const std::exception&) {
        // The plant the bridge runs was built from these parameters: this cannot fail; say nothing more.
    }
    banner_->showFailure(lane, message, causes, keeper_->has(0) || keeper_->has(1));
}

void LabTuning::restoreUpright()
{
    core::Scenario target = parts_.bridge->scenario();
    bool any = false;
    for (int lane = 0; lane < 2 && lane < static_cast<int>(target.lanes.size()); ++lane)
        if (keeper_->has(lane)) {
            target.lanes[lane].params = keeper_->last(lane);
            any = true;
        }
    if (!any) return;
    history_->applyAsEdit(target, tr("restore the last upright settings"));
    parts_.bridge->reset();
    banner_->hide();
    if (run_) run_();
}

}  // namespace hsmc::ui
