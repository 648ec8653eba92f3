// SPDX-License-Identifier: MIT
#pragma once
// hsmc-cli run --kick TIME:JOINT:SIZE[:DURATION] — a kick (core/sim/KickPulse.h) added to the run's
// event log: at the sample round(TIME / Ts) of the starting Ts, a torque of SIZE N·m on joint JOINT
// (joint1, joint2) or a force of SIZE N on the cart (cart), for DURATION s (default 0.05).
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QString>

namespace hsmc::app {

/// The default DURATION of --kick, s (the lab's default too).
inline constexpr double kDefaultKickDuration = 0.05;

/// Reads one --kick value for scenario s (checked) into events. False with error set (what is
/// wrong, without the option's name) when it cannot be a kick of s's plant within its duration.
bool addKick(const QString& text, const core::Scenario& s, core::EventLog& events, QString& error);

}  // namespace hsmc::app
