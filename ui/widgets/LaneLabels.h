// SPDX-License-Identifier: MIT
#pragma once
// The words the lab shows for a lane (one controller on one copy of the plant): its name, the
// short tag under a column header and the header's tooltip. Names come from core's
// ControllerKind (core/control/ControllerKind.h), colours from palette::laneColour (Palette.h);
// nothing here restates either.
#include "control/ControllerKind.h"
#include "sim/Scenario.h"

#include <QCoreApplication>
#include <QString>

namespace hsmc::ui {

/// The kind of lane `lane` of s (its controller id looked up in core's table).
[[nodiscard]] inline const core::ControllerKind& laneKind(const core::Scenario& s, std::size_t lane)
{
    return core::controllerKind(s.lanes.at(lane).controller);
}

/// "HRSMC", "HRFSMC".
[[nodiscard]] inline QString laneName(const core::ControllerKind& kind)
{
    return QString::fromUtf8(kind.displayName.data(), static_cast<qsizetype>(kind.displayName.size()));
}

/// What sets the controller apart, for a column header: "constant η", "fuzzy η(Sₙ)"; empty for a
/// kind without one.
[[nodiscard]] inline QString laneTag(const core::ControllerKind& kind)
{
    if (kind.id == "hrsmc") return QCoreApplication::translate("LaneLabels", "constant η");
    if (kind.id == "hrfsmc") return QCoreApplication::translate("LaneLabels", "fuzzy η(Sₙ)");
    return {};
}

/// The column header's tooltip: the method in one sentence.
[[nodiscard]] inline QString laneToolTip(const core::ControllerKind& kind)
{
    if (kind.id == "hrsmc")
        return QCoreApplication::translate("LaneLabels",
                                           "Hierarchical robust sliding mode control: constant switching gain η");
    if (kind.id == "hrfsmc")
        return QCoreApplication::translate(
            "LaneLabels", "Hierarchical robust fuzzy sliding mode control: switching gain η(Sₙ) from the fuzzy block");
    return QString::fromUtf8(kind.summary.data(), static_cast<qsizetype>(kind.summary.size()));
}

}  // namespace hsmc::ui
