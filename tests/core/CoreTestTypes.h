// SPDX-License-Identifier: MIT
#pragma once
// Metatype declarations so QtTest's data-driven rows can carry the core's value types.
#include "model/Types.h"

#include <QMetaType>

#include <array>
#include <string>
#include <vector>

Q_DECLARE_METATYPE(hsmc::core::State)
Q_DECLARE_METATYPE(hsmc::core::SubVec)
Q_DECLARE_METATYPE(std::string)
using FuzzyArray = std::array<double, 7>;
Q_DECLARE_METATYPE(FuzzyArray)
Q_DECLARE_METATYPE(std::vector<double>)
