// SPDX-License-Identifier: MIT
#pragma once
// LanePicker: which controller each of the lab's two lanes holds — a combo box per lane listing
// every controller core knows (core::controllerKinds(): HRSMC, HRFSMC, then the baselines), each
// in its lane colour. Picking one emits picked(); the lab window makes it one undoable edit
// (LabWindow::setLaneController). setScenario() shows the lanes without emitting.
#include "sim/Scenario.h"

#include <QString>
#include <QWidget>

class QComboBox;

namespace hsmc::ui {

class LanePicker : public QWidget {
    Q_OBJECT
public:
    explicit LanePicker(QWidget* parent = nullptr);

    /// Shows s's lane controllers (no signal).
    void setScenario(const core::Scenario& s);
    /// The combo box of lane `lane` (0 or 1).
    [[nodiscard]] QComboBox* box(int lane) const { return boxes_[lane]; }

    /// Lane `lane` switched to controller `controller`, keeping what both controllers read and
    /// taking `defaults`' values (the plant's paper case) for what only the new one reads.
    [[nodiscard]] static core::Lane switched(const core::Lane& lane, const std::string& controller,
                                             const core::ControllerParams& defaults);

signals:
    /// The user picked controller id `controller` for lane `lane`.
    void picked(int lane, const QString& controller);

private:
    QComboBox* boxes_[2] = {nullptr, nullptr};
};

}  // namespace hsmc::ui
