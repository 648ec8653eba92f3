// SPDX-License-Identifier: MIT
#include "RealPlant.h"

#include "EditHistory.h"
#include "EditRouter.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"
#include "TruePlantPanel.h"

#include "bridge/SimulationBridge.h"
#include "io/Preset.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QTabWidget>

#include <algorithm>

namespace hsmc::ui {

RealPlant::RealPlant(QMainWindow* window, SimulationBridge* bridge, QDockWidget* parameters)
    : QObject(window), bridge_(bridge), panel_(new TruePlantPanel)
{
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(260);  // as the gains' tab
    // A tab of the parameters' dock: it hides and shows with it (presentation mode, F6).
    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("parameterTabs"));
    tabs_->setDocumentMode(true);
    if (parameters && parameters->widget()) tabs_->addTab(parameters->widget(), tr("Gains"));
    tabs_->addTab(scroll, tr("Real plant"));
    tabs_->setTabToolTip(tabs_->count() - 1, tr("The plant both controllers meet, when it is not their model"));
    if (parameters) parameters->setWidget(tabs_);

    realistic_ = new QAction(tr("Realistic plant"), window);
    realistic_->setObjectName(QStringLiteral("actionRealistic"));
    realistic_->setCheckable(true);
    realistic_->setShortcut(QKeySequence(Qt::Key_P));
    realistic_->setToolTip(
        tr("Ideal / Realistic (P): run both controllers on the plant's documented realistic plant — parameter "
           "errors, friction, an input limit, lag, delay, encoders — or on the exact model again. Undoable, "
           "marked on the plots; the gains stay."));
    window->addAction(realistic_);
    connect(realistic_, &QAction::triggered, this, &RealPlant::switchTo);
    panel_->setSwitch(realistic_);
    connect(bridge_, &SimulationBridge::cleared, this, [this] { panel_->resetTaken(bridge_->scenario().truePlant); });
}

void RealPlant::wire(EditRouter* router, EditHistory* history, ParameterPanel* params, PlotPanel* plots)
{
    history_ = history;
    params_ = params;
    connect(panel_, &TruePlantPanel::truePlantEdited, router, &EditRouter::editTruePlant);
    connect(panel_, &TruePlantPanel::sliderReleased, history,
            [history](const QString& key) { history->released(QStringLiteral("true.") + key); });
    connect(router, &EditRouter::accepted, this, &RealPlant::show);
    connect(router, &EditRouter::refused, this, &RealPlant::show);
    // A drag of one of the panel's sliders is one undo step and one mark, like a gain's.
    history->setHeld([previous = history->held(), this](const QString& name) {
        if (!name.startsWith(QStringLiteral("true."))) return previous && previous(name);
        const ParameterSlider* c = panel_->control(name.mid(5));
        return c && c->isHeld();
    });
    plots->setEditHeld([previous = plots->editHeld(), this] {
        for (const ParameterSlider* c : panel_->controls())
            if (c->isHeld()) return true;
        return previous && previous();
    });
    connect(panel_, &TruePlantPanel::sliderReleased, plots, &PlotPanel::releaseEdits);
    plots_ = plots;
}

std::optional<core::TruePlant> RealPlant::realisticFor(const std::string& plantId)
{
    for (const QString& path : io::builtInPresets()) {
        const io::PresetResult r = io::loadPreset(path);
        if (r.ok() && r.scenario->plant == plantId && !r.scenario->truePlant.ideal()) return r.scenario->truePlant;
    }
    return std::nullopt;
}

void RealPlant::loaded(std::shared_ptr<const core::Plant> plant)
{
    const core::Scenario& s = bridge_->scenario();
    preset_ = realisticFor(s.plant);
    realistic_->setEnabled(preset_.has_value());
    plant_ = plant;
    panel_->setPlant(std::move(plant), s.truePlant);
    show();
}

void RealPlant::show()
{
    const core::TruePlant& t = bridge_->scenario().truePlant;
    panel_->showTruePlant(t);
    realistic_->setChecked(!t.ideal());
    realistic_->setText(t.ideal() ? tr("Ideal plant") : tr("Realistic plant"));
    if (params_) params_->showTruePlant(t);
    // A plant that is not its model: a row of d_eff against D, where the Lyapunov argument stops
    // holding (kept when the plant is ideal again: a row does not come and go with an undo).
    if (!plots_ || !plant_ || t.ideal()) return;
    std::vector<PlotRow> rows = plots_->rows();
    for (const PlotRow& r : rows)
        if (std::find(r.signalIds.begin(), r.signalIds.end(), "d_eff") != r.signalIds.end()) return;
    rows.push_back(mismatchRow(*plant_));
    plots_->setRows(std::move(rows));
}

void RealPlant::showTab()
{
    tabs_->setCurrentIndex(tabs_->count() - 1);
}

void RealPlant::switchTo(bool realistic)
{
    if (!history_ || (realistic && !preset_)) return show();
    core::Scenario target = bridge_->scenario();
    target.truePlant = realistic ? *preset_ : core::TruePlant{};
    history_->applyAsEdit(target, realistic ? tr("realistic plant") : tr("ideal plant"));
    show();
}

}  // namespace hsmc::ui
