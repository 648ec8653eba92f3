// SPDX-License-Identifier: MIT
#pragma once
// ParameterPanel: every tunable of HRSMC/HRFSMC and the run (help: method.md, conventions.md) as
// labelled slider + spin box pairs with units and tooltips, a badge per c_i telling whether
// c_i < c_i0 (help: method.md, section 8),
// and a selector for which controller an edit applies to (Both by default).
//
// GUI thread only. The panel does not talk to the simulation: it emits what the user edited and
// the lab window forwards it to the SimulationBridge; a refused edit comes back as showError()
// and showScenario() puts the accepted values back.
#include "bridge/SimulationBridge.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <QMap>
#include <QString>
#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;
class QTimer;
class QVBoxLayout;

namespace hsmc::ui {

class ParameterSlider;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    /// Rebuilds the controls for the plant's n and shows s's values.
    void setScenario(const core::Scenario& s, std::shared_ptr<const core::Plant> plant);
    /// Shows s's values for the selected target (no signals).
    void showScenario(const core::Scenario& s);
    /// A visible message under the controls; empty clears it.
    void showError(const QString& message);
    /// A visible note (amber) that stays a few seconds, e.g. a typed value that was clamped.
    void showNotice(const QString& message);
    [[nodiscard]] QString notice() const;

    [[nodiscard]] Target target() const;
    /// The control for a controller parameter name ("c1", "k1", …) or a run setting
    /// ("amplitude", "ts"); nullptr if there is none.
    [[nodiscard]] ParameterSlider* control(const QString& name) const { return controls_.value(name, nullptr); }

signals:
    void parameterEdited(hsmc::ui::Target target, const QString& name, double value);
    void mismatchEdited(hsmc::ui::Target target, hsmc::core::MismatchTerm term);
    void simulationEdited(const hsmc::core::SimulationConfig& config);

private:
    ParameterSlider* addSlider(QWidget* box, const QString& name, const QString& label, const QString& unit, double min,
                               double max, int decimals, bool log, const QString& tooltip);
    void updateBadges();
    [[nodiscard]] const core::ControllerParams& shown() const;

    core::Scenario scenario_;
    std::shared_ptr<const core::Plant> plant_;
    QVBoxLayout* layout_ = nullptr;
    QWidget* body_ = nullptr;
    QComboBox* targetBox_ = nullptr;
    QComboBox* mismatchBox_ = nullptr;
    QCheckBox* disturbanceBox_ = nullptr;
    QSpinBox* seedBox_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* notice_ = nullptr;
    QTimer* noticeTimer_ = nullptr;
    QMap<QString, ParameterSlider*> controls_;
    QMap<QString, QLabel*> badges_;
};

}  // namespace hsmc::ui
