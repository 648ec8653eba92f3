// SPDX-License-Identifier: MIT
#include "KickOption.h"

#include "OptionValues.h"
#include "sim/KickPulse.h"

#include <QStringList>

#include <cmath>

namespace hsmc::app {

bool addKick(const QString& text, const core::Scenario& s, core::EventLog& events, QString& error)
{
    const QStringList parts = text.split(':');
    if (parts.size() < 3 || parts.size() > 4) {
        error = "give TIME:JOINT:SIZE or TIME:JOINT:SIZE:DURATION, e.g. 1.5:joint2:0.1:0.05";
        return false;
    }
    const auto plant = core::makePlant(s.plant, s.plantParams);
    const auto t = OptionValues::number(parts[0]);
    if (!t || *t < 0.0 || *t > s.duration) {
        error = "the time '" + parts[0] + "' is not a number of seconds within the run (0 … " +
                QString::number(s.duration) + " s)";
        return false;
    }
    core::Event e;
    e.kind = core::EventKind::Kick;
    e.sample = static_cast<std::uint64_t>(std::llround(*t / s.sim.ts));
    e.joint = -1;
    QStringList keys;
    for (int j = 0; j < plant->subsystems(); ++j) {
        const QString key =
            QString::fromUtf8(plant->jointKey(j).data(), static_cast<qsizetype>(plant->jointKey(j).size()));
        keys << key;
        if (key == parts[1]) e.joint = j;
    }
    if (e.joint < 0) {
        error = "the " + QString::fromUtf8(plant->displayName().data()) + " has no joint '" + parts[1] + "' (" +
                keys.join(", ") + ")";
        return false;
    }
    const auto size = OptionValues::number(parts[2]);
    const auto duration = parts.size() == 4 ? OptionValues::number(parts[3]) : std::optional(kDefaultKickDuration);
    if (!size || !duration) {
        error = "SIZE and DURATION must be numbers ('" + parts.mid(2).join(':') + "')";
        return false;
    }
    e.size = *size;
    e.duration = *duration;
    if (auto why = core::checkKick(e, *plant, s.sim.ts)) {
        error = QString::fromStdString(*why);
        return false;
    }
    events.add(std::move(e));
    return true;
}

}  // namespace hsmc::app
