// SPDX-License-Identifier: MIT
#pragma once
// ParameterSpec: how the parameter panel shows one controller parameter — its group, symbol,
// unit, slider range and tooltip — from the parameter's name (core::parameterNames), the plant's
// slope bounds and the paper's values, for any n. A name the lab has no text for (a controller
// added later) still gets a slider: in a group named after the controllers that read it, with a
// logarithmic range around its default value.
#include "ParameterSlider.h"

#include "plants/Plant.h"

#include <QString>

#include <string>

namespace hsmc::ui {

struct ParameterSpec {
    enum class Group {
        None,      ///< not on the panel (the fuzzy peaks and centres: the fuzzy editor has them)
        Surfaces,  ///< the slopes c_i and layer weights lambda_i
        Law,       ///< k, eta, dbar_i
        Fuzzy,     ///< k1, s_scale
        Other,     ///< any other name: groupTitle says whose
    };
    Group group = Group::Other;
    QString groupTitle;  ///< Other: the controllers that read it, e.g. "LQR"
    QString label;       ///< "c₁", "λ₂", "η"
    QString unit;        ///< "1/s" or empty
    ParameterSlider::Range range;
    QString tooltip;
};

/// The spec of parameter `name` for `plant` (nullptr: no bounds known). `paperValue` is the
/// parameter's default (the paper's case), which sets the range of a slope and of an unknown name.
/// `laneNames` name the two lanes for the tooltips that compare them.
[[nodiscard]] ParameterSpec parameterSpec(const std::string& name, const core::Plant* plant, double paperValue,
                                          const QString (&laneNames)[2]);

}  // namespace hsmc::ui
