// SPDX-License-Identifier: MIT
#pragma once
// A complete, plain description of a side-by-side run: the plant, x0, both controllers'
// parameters and the simulation settings. Presets serialise it; the CLI, the GUI and the tests
// build simulators from it.
#include "control/ControllerParams.h"
#include "plants/Plant.h"
#include "sim/SimulationConfig.h"
#include "sim/Simulator.h"
#include "sim/TruePlant.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

/// One controller on one copy of the plant.
struct Lane {
    std::string controller = "hrsmc";  ///< a ControllerKind id (control/ControllerKind.h)
    ControllerParams params;
};

/// Most lanes a scenario may run side by side; the lab shows two.
inline constexpr std::size_t kMaxLanes = 4;
/// The lab's side-by-side pair: lane 0 and lane 1 (by default HRSMC | HRFSMC).
inline constexpr std::size_t kLabLanes = 2;

struct Scenario {
    std::string plant = "pendubot";
    std::map<std::string, double> plantParams;  ///< overrides of the plant's paper parameters: the nominal model
    /// How the plant the integrator advances differs from the nominal model (default: not at all).
    /// Every lane meets the same true plant.
    TruePlant truePlant;
    State x0{};
    double duration = 5.0;  ///< s
    /// The controllers side by side, each on its own copy of the plant, all from x0 and with the
    /// same disturbance sequence. Default: HRSMC | HRFSMC.
    std::vector<Lane> lanes{Lane{"hrsmc", {}}, Lane{"hrfsmc", {}}};
    SimulationConfig sim;

    /// The paper's case for a plant (help: conventions.md, "The paper's cases"); every lane gets the paper's
    /// gains, HRFSMC's post-processing gain is k1.
    /// Throws std::invalid_argument for an unknown plant.
    [[nodiscard]] static Scenario paper(std::string_view plantId, double k1 = 0.01);
};

/// The first thing wrong with s, naming the field; nullopt when a simulator can be built.
/// Besides each part's own checks: the duration is at least one sample period Ts.
[[nodiscard]] std::optional<std::string> validate(const Scenario& s);

/// The paper's controller parameters for a plant (both controllers start from these).
[[nodiscard]] ControllerParams paperParams(const Plant& plant, double k1 = 0.01);

/// A controller parameter of a scenario that is not the paper's.
struct ParameterChange {
    std::size_t lane = 0;
    std::string controller;  ///< the lane's ControllerKind id
    std::string name;        ///< a parameterNames() name
    double value = 0.0;
    double paper = 0.0;
};
/// The parameters each lane's controller reads (controllerReads) whose value differs from the
/// paper's case for s.plant (paperParams with k1 = 0.01), lane by lane in parameterNames order.
/// Throws std::invalid_argument for an unknown plant.
[[nodiscard]] std::vector<ParameterChange> differencesFromPaper(const Scenario& s);
/// The index of the first lane running controller id, or nullopt.
[[nodiscard]] std::optional<std::size_t> findLane(const Scenario& s, std::string_view controllerId);

/// A simulator with every lane of s. Throws std::invalid_argument if s is invalid.
[[nodiscard]] Simulator makeSimulator(const Scenario& s);
/// A simulator with lane `lane` of s alone. Throws std::invalid_argument if s is invalid.
[[nodiscard]] Simulator makeSingle(const Scenario& s, std::size_t lane);

}  // namespace hsmc::core
