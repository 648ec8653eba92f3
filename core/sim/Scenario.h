#pragma once
// A complete, plain description of a side-by-side run: the plant, x0, both controllers'
// parameters and the simulation settings. Presets serialise it; the CLI, the GUI and the tests
// build simulators from it.
#include "control/ControllerParams.h"
#include "plants/Plant.h"
#include "sim/SimulationConfig.h"
#include "sim/Simulator.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace hsmc::core {

struct Scenario {
    std::string plant = "pendubot";
    std::map<std::string, double> plantParams;  ///< overrides of the plant's paper parameters
    State x0{};
    double duration = 5.0;  ///< s
    ControllerParams hrsmc;
    ControllerParams hrfsmc;
    SimulationConfig sim;

    /// The paper's case for a plant (SPEC §5), HRFSMC with post-processing gain k1.
    /// Throws std::invalid_argument for an unknown plant.
    [[nodiscard]] static Scenario paper(std::string_view plantId, double k1 = 0.01);
};

/// The first thing wrong with s, naming the field; nullopt when a simulator can be built.
[[nodiscard]] std::optional<std::string> validate(const Scenario& s);

/// The paper's controller parameters for a plant (both controllers start from these).
[[nodiscard]] ControllerParams paperParams(const Plant& plant, double k1 = 0.01);

/// A simulator with lanes {HRSMC, HRFSMC} for s. Throws std::invalid_argument if s is invalid.
[[nodiscard]] Simulator makeSideBySide(const Scenario& s);
/// A simulator with a single lane: "hrsmc" or "hrfsmc".
[[nodiscard]] Simulator makeSingle(const Scenario& s, std::string_view controllerId);

}  // namespace hsmc::core
