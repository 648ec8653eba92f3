// SPDX-License-Identifier: MIT
#pragma once
// ParameterPanel: every tunable of both lanes' controllers and of the run (Help ▸ The method, The
// parameters) as labelled slider + spin box pairs with units and tooltips (ParameterSpec: from
// the parameter's name, for any n and any controller; only what the targeted lanes' controllers
// read is shown, core::controllerReads), a badge per c_i
// telling whether c_i < c_i0 (the stability condition) with the bound's value and a symbol, and a
// selector for which controller an edit applies to (Both by default).
//
// GUI thread only. The panel does not talk to the simulation: it emits what the user edited and
// the lab window forwards it to the SimulationBridge. The controller parameters it shows are the
// ones the simulation reports as applied (showApplied, from SimulationBridge::paramsApplied), so
// what the sliders show is what runs: after an edit a control shows the user's value until the
// report arrives, then the simulation's. A refused edit comes back as showError() and showHeld(),
// which puts the held values back.
#include "bridge/SimulationBridge.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <QMap>
#include <QString>
#include <QWidget>

#include <memory>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QGroupBox;
class QComboBox;
class QLabel;
class QSpinBox;
class QTimer;
class QVBoxLayout;

namespace hsmc::ui {

class LanePicker;
class ParameterSlider;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    /// Rebuilds the controls for the plant's n and the scenario's lanes, and shows s's values.
    void setScenario(const core::Scenario& s, std::shared_ptr<const core::Plant> plant);
    /// Shows s's values for the selected target (no signals): its lanes' parameters as the held
    /// ones and its simulation settings.
    void showScenario(const core::Scenario& s);
    /// The parameters lane `lane` (0 or 1) holds now, as the simulation reported them; shown for
    /// the selected target (a control the user is dragging is left alone until released).
    void showApplied(int lane, const core::ControllerParams& params);
    /// Every control back to the held values: the applied parameters and these settings.
    void showHeld(const core::SimulationConfig& sim);
    /// The simulation settings as the bridge holds them (after an accepted edit).
    void showSimulation(const core::SimulationConfig& sim);
    /// The true plant the lanes meet: a notice when it is not the model, and each c_i badge shows
    /// the true plant's bound c_i0 beside the model's ("… · true 60.12") when its parameters differ.
    void showTruePlant(const core::TruePlant& truth);
    /// The text of c_i's bound badge, e.g. "c₁ < c₁₀ = 66.97 ✓" (i from 1).
    [[nodiscard]] static QString badgeText(int i, double c, double bound);
    /// A visible message under the controls; empty clears it.
    void showError(const QString& message);
    /// A visible note (amber) that stays a few seconds, e.g. a typed value that was clamped.
    void showNotice(const QString& message);
    [[nodiscard]] QString notice() const;

    [[nodiscard]] Target target() const;
    /// Each lane's controller (its picked() signal is the lab window's to act on).
    [[nodiscard]] LanePicker* lanePicker() const { return lanePicker_; }
    /// The control for a controller parameter name ("c1", "k1", …) or a run setting
    /// ("amplitude", "ts"); nullptr if there is none.
    [[nodiscard]] ParameterSlider* control(const QString& name) const { return controls_.value(name, nullptr); }
    [[nodiscard]] QList<ParameterSlider*> controls() const { return controls_.values(); }

signals:
    void parameterEdited(hsmc::ui::Target target, const QString& name, double value);
    void mismatchEdited(hsmc::ui::Target target, hsmc::core::MismatchTerm term);
    void simulationEdited(const hsmc::core::SimulationConfig& config);
    /// The user let go of the slider of `name`: a drag's edits are complete (one undo step).
    void sliderReleased(const QString& name);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void placeBadges();
    void addBadge(QWidget* surfaces, const QString& key);
    /// Whether an edit of the selected target goes to lane `lane`.
    [[nodiscard]] bool targets(int lane) const;
    void setRowVisible(const QString& key, bool visible);
    ParameterSlider* addSlider(QWidget* box, const QString& name, const QString& label, const QString& unit, double min,
                               double max, int decimals, bool log, const QString& tooltip);
    void updateBadges();
    void showControls();
    [[nodiscard]] const core::ControllerParams& shown() const;

    core::ControllerParams applied_[2];  // what each lane's controller holds
    core::SimulationConfig sim_;         // the run's settings as the bridge holds them
    std::shared_ptr<const core::Plant> plant_;
    QVBoxLayout* layout_ = nullptr;
    QWidget* body_ = nullptr;
    QComboBox* targetBox_ = nullptr;
    LanePicker* lanePicker_ = nullptr;
    QComboBox* mismatchBox_ = nullptr;
    QCheckBox* disturbanceBox_ = nullptr;
    QSpinBox* seedBox_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* notice_ = nullptr;
    QTimer* noticeTimer_ = nullptr;
    QMap<QString, ParameterSlider*> controls_;
    QMap<QString, QLabel*> labels_;   // each control's label (hidden with it)
    std::vector<QGroupBox*> groups_;  // the controllers' groups (hidden when none of their rows is shown)
    std::string lanes_[2];            // each lane's controller id
    QMap<QString, QLabel*> badges_;
    QMap<QString, int> badgeRows_;  // the grid row of each badge's slider (the next row is kept free)
    bool badgesBeside_ = true;
    QWidget* surfaces_ = nullptr;  // the group with the slopes and their badges
    QLabel* truthNotice_ = nullptr;
    std::optional<core::SubVec> trueBounds_;  // the true plant's c_i0 when its parameters differ
};

}  // namespace hsmc::ui
