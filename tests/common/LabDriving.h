// SPDX-License-Identifier: MIT
#pragma once
// Driving the lab window as a user would, for the lab's tests: type a value into a field and
// press Enter; read back what the simulation applied.
#include "LabWindow.h"
#include "bridge/SimulationBridge.h"
#include "control/ControllerParams.h"

#include <QDoubleSpinBox>
#include <QString>
#include <QtTest>

namespace hsmc::test {

/// Types text into a spin box (its old text selected first) and presses Enter.
inline void typeInto(QDoubleSpinBox* spin, const QString& text)
{
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Enter);
}

/// The named parameter the simulation holds for a lane now (−1 for an unknown name).
inline double applied(const ui::LabWindow& w, int lane, const char* name)
{
    return core::getParameter(w.bridge()->appliedParams(lane), name).value_or(-1.0);
}

}  // namespace hsmc::test
