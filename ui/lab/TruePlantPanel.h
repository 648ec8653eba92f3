// SPDX-License-Identifier: MIT
#pragma once
// TruePlantPanel: the "Real plant" section of the lab — how the plant both controllers meet
// differs from the model they compute with (core/sim/TruePlant.h): the relative error of each of
// the plant's parameters, viscous and Coulomb friction per coordinate, the input limit u_max, the
// actuator lag τ, the actuation and measurement delays and what the controller sees (exact, noisy
// or encoder counts), with the one-click Ideal / Realistic switch (RealPlant's action) on top.
//
// Errors, friction, u_max, τ and the measurement take effect at once, from the current sample on;
// the delays at the next reset (a delay line keeps its length within a run): the panel says so,
// and says when an edited delay waits for the reset. Like ParameterPanel it never talks to the
// simulation: it emits the whole true plant it wants (truePlantEdited) and shows what the bridge
// holds (showTruePlant). GUI thread only.
#include "plants/Plant.h"
#include "sim/TruePlant.h"

#include <QList>
#include <QMap>
#include <QString>
#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QSpinBox;
class QTimer;
class QToolButton;
class QAction;
class QVBoxLayout;

namespace hsmc::ui {

class ParameterSlider;

class TruePlantPanel : public QWidget {
    Q_OBJECT
public:
    explicit TruePlantPanel(QWidget* parent = nullptr);

    /// Rebuilds the controls for the plant (its parameters, its n) and shows truth; truth's delays
    /// are the ones the run has now (a load or a reset).
    void setPlant(std::shared_ptr<const core::Plant> plant, const core::TruePlant& truth);
    /// Shows truth (no signal): after an accepted edit, an undo, a refusal.
    void showTruePlant(const core::TruePlant& truth);
    /// The run was reset or loaded with truth: its delays are the ones in effect now.
    void resetTaken(const core::TruePlant& truth);
    /// The Ideal / Realistic switch, shown as a button at the top.
    void setSwitch(QAction* realistic);

    /// A slider of the panel by its edit key ("err.m1", "fric.v1", "u_max", "lag", …) or nullptr.
    [[nodiscard]] ParameterSlider* control(const QString& key) const { return controls_.value(key, nullptr); }
    [[nodiscard]] QList<ParameterSlider*> controls() const { return controls_.values(); }
    /// The note under the delays: empty, or that an edited delay waits for the next reset.
    [[nodiscard]] QString pendingNote() const;

signals:
    /// The user changed one setting: truth is the whole true plant wanted, key the setting's edit
    /// name (sim/EventLog.h), text the change for people ("m1 error = +10 %").
    void truePlantEdited(const hsmc::core::TruePlant& truth, const QString& key, const QString& text);
    /// The user let go of the slider of key.
    void sliderReleased(const QString& key);

private:
    ParameterSlider* addSlider(QWidget* box, const QString& key, const QString& label, const QString& unit, double min,
                               double max, int decimals, bool log, const QString& tooltip);
    void edit(const QString& key, double value);
    void showControls();
    void updatePending();

    std::shared_ptr<const core::Plant> plant_;
    core::TruePlant truth_;   // as the bridge holds it
    core::TruePlant active_;  // its delays are the ones the run has (since the last reset)
    QVBoxLayout* layout_ = nullptr;
    QWidget* body_ = nullptr;
    QToolButton* switch_ = nullptr;
    QLabel* summary_ = nullptr;
    QLabel* notice_ = nullptr;  // a typed value was clamped to the control's range
    QTimer* noticeTimer_ = nullptr;
    QComboBox* measurement_ = nullptr;
    QSpinBox* actuationDelay_ = nullptr;
    QSpinBox* measurementDelay_ = nullptr;
    QLabel* pending_ = nullptr;
    QWidget* noiseBox_ = nullptr;
    QWidget* encoderBox_ = nullptr;
    QMap<QString, ParameterSlider*> controls_;
};

}  // namespace hsmc::ui
