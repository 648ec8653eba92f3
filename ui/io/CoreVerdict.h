// SPDX-License-Identifier: MIT
#pragma once
// CoreVerdict: asks the core whether one field's value is allowed, so the preset reader states
// no limit of its own and still blames the field. The field alone is set on a copy of a valid
// object, and core::validate() of that copy speaks: "simulation.ts: the sample period Ts must be
// at most 1 s, got 2".
#include "JsonFieldReader.h"
#include "control/ControllerParams.h"
#include "model/Format.h"
#include "sim/Scenario.h"
#include "sim/SimulationConfig.h"

#include <QJsonValue>
#include <QString>

#include <cmath>
#include <string>

namespace hsmc::io {

class CoreVerdict {
public:
    /// Refuses (JsonRefusal) "where: <core's words>, got <value>" when core::validate of
    /// `valid` with set() applied has something to say.
    template <typename T, typename Set>
    static void check(const T& valid, const QString& where, double got, Set&& set)
    {
        T probe = valid;
        set(probe);
        if (auto why = core::validate(probe))
            JsonFieldReader::refuse(
                QStringLiteral("%1: %2, got %3")
                    .arg(where, QString::fromStdString(*why), QString::fromStdString(core::num(got))));
    }

    /// The same for an object as a whole (no single value to quote).
    template <typename T>
    static void checkWhole(const T& value, const QString& where)
    {
        if (auto why = core::validate(value))
            JsonFieldReader::refuse(where.isEmpty()
                                        ? QString::fromStdString(*why)
                                        : QStringLiteral("%1: %2").arg(where, QString::fromStdString(*why)));
    }
};

}  // namespace hsmc::io
