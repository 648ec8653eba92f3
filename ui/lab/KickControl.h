// SPDX-License-Identifier: MIT
#pragma once
// KickControl: the lab's way to push the plant by hand (core/sim/KickPulse.h). The Kick action
// (K, Simulation ▸ Kick the plant, the toolbar's Kick button) kicks the joint chosen in the
// button's drop-down settings — joint or cart, size, duration (50 ms by default) — and Ctrl+drag
// on either animation kicks the joint nearest the press (widgets/KickDrag.h) for that duration.
// Both ask through kickRequested; the window sends it to the simulation, which kicks both lanes at
// one sample. A plant switch resets the settings to the plant's reference kick. GUI thread only.
#include "plants/Plant.h"

#include <QObject>

#include <memory>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QToolButton;
class QWidget;

namespace hsmc::ui {

class KickDrag;
class PlantView;

class KickControl : public QObject {
    Q_OBJECT
public:
    /// kick: the action that kicks with the current settings (the button's default action).
    KickControl(QAction* kick, QWidget* parent);

    /// The toolbar's button: the action, with the settings in its drop-down.
    [[nodiscard]] QToolButton* button() const { return button_; }
    /// Ctrl+drag on view kicks too.
    void watch(PlantView* view);
    /// The joints of plant to choose from; its reference kick, 50 ms.
    void setPlant(const std::shared_ptr<const core::Plant>& plant);

    [[nodiscard]] int joint() const;        ///< coordinate index (core::Event::joint)
    [[nodiscard]] double size() const;      ///< N·m on a joint, N on the cart
    [[nodiscard]] double duration() const;  ///< s
    void setJoint(int joint);               ///< also sets the size to that joint's reference kick
    void setSize(double size);
    void setDuration(double seconds);

signals:
    void kickRequested(int joint, double size, double duration);

private:
    void jointChosen();

    std::shared_ptr<const core::Plant> plant_;
    QToolButton* button_ = nullptr;
    QComboBox* joint_ = nullptr;
    QDoubleSpinBox* size_ = nullptr;
    QDoubleSpinBox* durationMs_ = nullptr;
    KickDrag* drag_ = nullptr;
};

}  // namespace hsmc::ui
