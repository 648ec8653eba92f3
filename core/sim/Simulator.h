// SPDX-License-Identifier: MIT
#pragma once
// Runs one plant under several controllers side by side (SPEC §6). Every lane is a copy of the
// same plant, starts from the same x0 and sees the same disturbance sequence: the comparison is
// fair by construction.
//
// The step order, the same for every sample k (t_k = t of the last reset or Ts change + j·Ts):
//   1. the owner applies pending edits between calls to step() (setParams, setConfig, ...);
//   2. check every lane's x(t_k): non-finite or |x_j| > limit stops the run (no sample);
//   3. draw the disturbance d(t_k) once, for all lanes;
//   4. each controller computes u(t_k) from x(t_k) (zero-order hold); a singular law stops;
//   5. publish sample k of every lane;
//   6. integrate every lane over [t_k, t_k + Ts) with u and d held (RK4 substeps or controlled).
//
// Thread use: a Simulator is a plain object with no internal locking. One thread owns it; other
// threads talk to that thread (see ui/bridge/SimulationBridge.h). The plant is shared const.
#include "control/SlidingModeController.h"
#include "plants/Plant.h"
#include "sim/Disturbance.h"
#include "sim/Sample.h"
#include "sim/SimulationConfig.h"

#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace hsmc::core {

enum class RunStatus { Running, Diverged, Singular };

/// Everything that changes during a run, in one copyable struct: reset is an assignment.
struct SimulatorState {
    double t0 = 0.0;          ///< time at which the current Ts took effect
    std::uint64_t steps = 0;  ///< samples since t0: t_k = t0 + steps·Ts
    std::vector<State> x;     ///< one state per lane
    Disturbance disturbance;
    RunStatus status = RunStatus::Running;
    std::string message;  ///< why the run stopped, for people
};

class Simulator {
public:
    /// Throws std::invalid_argument when the config, a controller or x0 does not fit the plant.
    Simulator(std::shared_ptr<const Plant> plant, std::vector<std::unique_ptr<SlidingModeController>> lanes,
              const SimulationConfig& config, const State& x0);

    /// Advances one control sample; writes sample k of each lane into out (size lanes()).
    /// Returns false (writing nothing) once the run has stopped; see status() and message().
    bool step(std::span<Sample> out);
    /// Runs until t ≥ duration (rows t = 0, Ts, …, duration) or a stop; each row goes to sink(k, lane samples).
    template <typename Sink>
    void run(double duration, Sink&& sink);

    /// Back to t = 0, x = x0, disturbance reseeded; the parameters stay as edited.
    void reset();

    // Edits, applied at the next step boundary by the owner thread. Each validates first and
    // throws std::invalid_argument, changing nothing, when the value is not usable.
    void setParams(std::size_t lane, const ControllerParams& p);
    void setConfig(const SimulationConfig& c);
    void setInitialState(const State& x0);
    /// Replaces the plant (same subsystem count) keeping time, states and controllers.
    void setPlant(std::shared_ptr<const Plant> plant);

    [[nodiscard]] double time() const { return state_.t0 + static_cast<double>(state_.steps) * config_.ts; }
    [[nodiscard]] std::size_t lanes() const { return controllers_.size(); }
    [[nodiscard]] const SlidingModeController& controller(std::size_t lane) const { return *controllers_.at(lane); }
    [[nodiscard]] const Plant& plant() const { return *plant_; }
    [[nodiscard]] std::shared_ptr<const Plant> plantPtr() const { return plant_; }
    [[nodiscard]] const SimulationConfig& config() const { return config_; }
    [[nodiscard]] const State& initialState() const { return x0_; }
    [[nodiscard]] const State& state(std::size_t lane) const { return state_.x.at(lane); }
    [[nodiscard]] RunStatus status() const { return state_.status; }
    [[nodiscard]] const std::string& message() const { return state_.message; }

private:
    /// fbAtX: the plant's f, b at x (already computed for the controller), RK4's first stage.
    void integrate(State& x, double t, double u, const SubVec& d, const Dynamics& fbAtX) const;

    std::shared_ptr<const Plant> plant_;
    std::vector<std::unique_ptr<SlidingModeController>> controllers_;
    SimulationConfig config_;
    State x0_{};
    SimulatorState state_;
    std::vector<ControlOutput> scratch_;
    std::vector<Dynamics> fb_;  // f, b at each lane's x_k: for the law and RK4's first stage
};

template <typename Sink>
void Simulator::run(double duration, Sink&& sink)
{
    std::vector<Sample> rows(lanes());
    // Rows t_k for k = 0..K with K = round(duration / Ts): the last row is at t = duration.
    const auto last = static_cast<std::uint64_t>(std::llround(duration / config_.ts));
    for (std::uint64_t k = 0; k <= last; ++k) {
        if (!step(rows)) break;
        sink(k, std::span<const Sample>(rows));
    }
}

}  // namespace hsmc::core
