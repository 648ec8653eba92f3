// SPDX-License-Identifier: MIT
#pragma once
// How a run is sampled, integrated and disturbed, and where its plant counts as fallen.
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

namespace hsmc::core {

enum class Integrator {
    Rk4,         ///< fixed-step classic Runge–Kutta, `substeps` steps per sample (default)
    Controlled,  ///< error-controlled Cash–Karp 5(4) with absTol/relTol, restarted every sample
};

struct SimulationConfig {
    double ts = 1e-3;  ///< control sample period Ts, s (zero-order hold)
    int substeps = 4;  ///< RK4 steps per sample: h = Ts / substeps
    Integrator integrator = Integrator::Rk4;
    double absTol = 1e-10;  ///< controlled stepper tolerances
    double relTol = 1e-10;
    bool disturbance = true;  ///< d_i = amplitude·(2r − 1), r ~ U[0, 1), new every sample
    double amplitude = 0.1;
    std::uint64_t seed = 1;        ///< a run is reproducible from its seed
    double divergenceLimit = 1e3;  ///< stop when any |x_j| exceeds this or is not finite
    /// The envelope of Plant::envelope(): a link whose absolute angle from upright leaves
    /// ±angleLimit (rad), or a cart that leaves ±trackLimit (m, half the track), has fallen and
    /// stops the run (RunStatus::Fell). Both finite and > 0.
    double angleLimit = std::numbers::pi / 2;
    double trackLimit = 1.0;
};

/// The first thing wrong with c, in words a user can act on; nullopt when usable.
[[nodiscard]] std::optional<std::string> validate(const SimulationConfig& c);

}  // namespace hsmc::core
