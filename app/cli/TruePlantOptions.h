// SPDX-License-Identifier: MIT
#pragma once
// The true-plant options of `hsmc-cli run` and the commands that share its scenario options:
// --plant-error (relative errors of the real plant's parameters) and --friction (per joint or
// cart), each applied to a scenario or refused with a message naming the option and the item.
#include "sim/Scenario.h"

#include <QString>

namespace hsmc::app {

/// --plant-error m1=+20%,l1=-5%: relative errors of the true plant's parameters, in percent.
/// On refusal returns false with error set and s unchanged in its true plant.
[[nodiscard]] bool applyPlantErrors(core::Scenario& s, const QString& text, QString& error);
/// --friction joint1_viscous=0.001,cart_coulomb=0.5,v_s=0.02: friction of the true plant's joints (or cart).
[[nodiscard]] bool applyFriction(core::Scenario& s, const QString& text, QString& error);

}  // namespace hsmc::app
