// SPDX-License-Identifier: MIT
#pragma once
// LaneReader: one controller's object of a preset — a schema-2 lane
// {"controller": "hrsmc", "c": […], …} or a schema-1 "hrsmc"/"hrfsmc" object (the same
// parameters, no "controller") — read with every value checked by the core (CoreVerdict).
#include "JsonFieldReader.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

namespace hsmc::io {

class LaneReader {
public:
    /// A schema-2 lane: its controller id and parameters. Throws JsonRefusal naming the field.
    [[nodiscard]] static core::Lane lane(const JsonFieldReader& o, const core::Plant& plant);
    /// The parameters of a schema-1 controller object (the caller knows its controller).
    [[nodiscard]] static core::ControllerParams parameters(const JsonFieldReader& o, const core::Plant& plant);

private:
    static core::ControllerParams readParameters(const JsonFieldReader& o, const core::Plant& plant);
};

}  // namespace hsmc::io
