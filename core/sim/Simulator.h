// SPDX-License-Identifier: MIT
#pragma once
// Runs one plant under several controllers side by side (Help ▸ Method, "Simulation"). Every lane
// is a copy of the same plant, starts from the same x0 and sees the same disturbance sequence: the
// comparison is fair by construction.
//
// The step order, the same for every sample k (t_k = t of the last reset or Ts change + j·Ts):
//   1. apply pending edits: the owner's calls between two step()s (setParams, setConfig, apply an
//      event), or the events of the log that run() was given for sample k; a kick event starts a
//      force pulse on every lane's plant at this sample (sim/KickPulse.h);
//   2. check every lane's x(t_k): non-finite or |x_j| > divergence limit stops the run (Diverged);
//      a link or the cart outside the plant's envelope stops it (Fell); no sample is published;
//   3. draw the disturbance d(t_k) once, for all lanes (and, with measurement noise, the noise of
//      sample k once, for all lanes);
//   4. each lane's measurement y(t_k) of x(t_k) (sim/TruePlant.h; y = x for an ideal plant);
//      each controller computes u(t_k) from y(t_k), the nominal plant's f, b at y, and its memory
//      (zero-order hold); a singular law stops the run;
//   5. publish sample k of every lane;
//   6. the actuator turns u into the plant's input (saturation, delay, lag; u itself when ideal)
//      and every lane's true plant is integrated over [t_k, t_k + Ts) with it, d and the kicks
//      acting on sample k (generalised forces through M(x)⁻¹; RK4 substeps or controlled).
//
// Thread use: a Simulator is a plain object with no internal locking. One thread owns it; other
// threads talk to that thread (see sim/SimulationWorker.h). The plant is shared const.
#include "control/ControllerMemory.h"
#include "control/SlidingModeController.h"
#include "plants/Plant.h"
#include "sim/Disturbance.h"
#include "sim/EventLog.h"
#include "sim/KickPulse.h"
#include "sim/Sample.h"
#include "sim/SimulationConfig.h"
#include "sim/TruePlant.h"

#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace hsmc::core {

enum class RunStatus {
    Running,    ///< not stopped (a finished run that reached its duration is still Running)
    Diverged,   ///< a state left the divergence box or became non-finite, or the integrator failed
    Fell,       ///< a link or the cart left the plant's envelope (Plant::envelope)
    Singular,   ///< |Σ alpha_i b_i| fell below the singularity threshold
    Refused,    ///< an event could not be applied (or, for a batch item, the scenario is invalid)
    Cancelled,  ///< a batch or a measured run was cancelled (never set by the Simulator itself)
};

/// One lane's share of the simulator state: its copy of the plant and its controller's memory.
/// The true plant's memory (sim/TruePlant.h: delay lines, the lag's output) lives here beside x.
struct LaneState {
    State x{};                  ///< x(t_k), controller coordinates
    ControllerMemory memory{};  ///< the law's memory at t_k (zero at reset)
    // The true plant's memory (sim/TruePlant.h); empty or zero when its effect is off.
    std::vector<State> measured;   ///< measurement delay line: slot k mod N holds x(t_{k−N})
    std::vector<double> commands;  ///< actuation delay line: slot k mod N holds u_{k−N}
    double uLag = 0.0;             ///< the lagged actuator's output at t_k
    SubVec lastPositions{};        ///< quantised positions of the previous sample (rates by differencing)
    friend bool operator==(const LaneState&, const LaneState&) = default;
};

/// Everything that changes during a run, in one copyable struct: reset is an assignment, and a
/// copy taken with state() and given back to restore() continues exactly as the original did.
struct SimulatorState {
    double t0 = 0.0;           ///< time at which the current Ts took effect
    std::uint64_t steps = 0;   ///< samples since t0: t_k = t0 + steps·Ts
    std::uint64_t sample = 0;  ///< k of the next sample since reset (the event log's index)
    std::vector<LaneState> lanes;
    Disturbance disturbance;
    GaussianSource noise;          ///< measurement noise (seeded from the run seed, its own stream)
    std::vector<KickPulse> kicks;  ///< force pulses in progress, on every lane (sim/KickPulse.h)
    RunStatus status = RunStatus::Running;
    std::string message;  ///< why the run stopped, for people
};

class Simulator {
public:
    /// plant is the nominal model the controllers use; truth says how the plant the integrator
    /// advances differs from it (default: not at all). Throws std::invalid_argument when the
    /// config, a controller, x0 or truth does not fit the plant.
    Simulator(std::shared_ptr<const Plant> plant, std::vector<std::unique_ptr<SlidingModeController>> lanes,
              const SimulationConfig& config, const State& x0, const TruePlant& truth = {});

    /// Advances one control sample; writes sample k of each lane into out (size ≥ lanes()).
    /// Returns false (writing nothing) once the run has stopped; see status() and message().
    bool step(std::span<Sample> out);
    /// Runs until the sample at t = duration has been published (rows t = 0, Ts, …, duration
    /// from a reset; a Ts edit on the way changes the spacing, not the end) or a stop. Each row
    /// goes to sink(k, lane samples); a sink that returns bool ends the run early with false.
    /// events: applied before the samples they are stamped with (those before the current sample
    /// are history and are skipped); a refused event stops the run with status Refused.
    template <typename Sink>
    void run(double duration, Sink&& sink, const EventLog* events = nullptr);

    /// Back to t = 0, x = x0, memories zero, disturbance reseeded; the parameters stay as edited.
    void reset();

    // Edits, applied at the next step boundary by the owner thread. Each validates first and
    // throws std::invalid_argument, changing nothing, when the value is not usable.
    void setParams(std::size_t lane, const ControllerParams& p);
    /// A change of Ts restarts the time count at the current time (t stays continuous); a new
    /// seed takes effect at the next reset().
    void setConfig(const SimulationConfig& c);
    void setInitialState(const State& x0);
    /// A new true plant (sim/TruePlant.h), from the next sample on: parameter errors, friction,
    /// u_max, lag, measurement and noise at once (a lag switched on starts from the input the
    /// plant had, encoders switched on from the position they read now); the delays at the next
    /// reset() (a delay line keeps its length within a run). Throws std::invalid_argument,
    /// changing nothing, when t does not fit the plant.
    void setTruth(const TruePlant& t);
    /// Applies an edit event (sim/EventLog.h) now, all or nothing, or starts a kick's force pulse
    /// on every lane at the next sample. When it cannot be applied the run stops (status Refused,
    /// message() says why, naming the event) and false is returned.
    bool apply(const Event& e);
    /// Why kick event e cannot be applied now (sim/KickPulse.h: checkKick), or nullopt.
    [[nodiscard]] std::optional<std::string> checkKick(const Event& e) const;

    /// The whole changing state, to copy; restore() puts a copy back (same lanes; the settings
    /// and parameters are not part of it, so restore into a simulator configured alike).
    [[nodiscard]] const SimulatorState& state() const { return state_; }
    /// Throws std::invalid_argument (changing nothing) when s has another lane count.
    void restore(const SimulatorState& s);

    [[nodiscard]] double time() const { return state_.t0 + static_cast<double>(state_.steps) * config_.ts; }
    /// k of the next sample since the last reset (the index events are stamped with).
    [[nodiscard]] std::uint64_t sampleIndex() const { return state_.sample; }
    [[nodiscard]] std::size_t lanes() const { return controllers_.size(); }
    [[nodiscard]] const SlidingModeController& controller(std::size_t lane) const { return *controllers_.at(lane); }
    /// The nominal model (what the controllers compute f, b from).
    [[nodiscard]] const Plant& plant() const { return *plant_; }
    /// The plant the integrator advances (the nominal one when every parameter error is zero).
    [[nodiscard]] const Plant& truePlant() const { return *truePlant_; }
    [[nodiscard]] const TruePlant& truth() const { return truth_; }
    [[nodiscard]] const SimulationConfig& config() const { return config_; }
    [[nodiscard]] const State& state(std::size_t lane) const { return state_.lanes.at(lane).x; }
    [[nodiscard]] const ControllerMemory& memory(std::size_t lane) const { return state_.lanes.at(lane).memory; }
    [[nodiscard]] RunStatus status() const { return state_.status; }
    [[nodiscard]] const std::string& message() const { return state_.message; }

private:
    /// fbAtX: the plant's f, b at x (already computed for the controller), RK4's first stage.
    /// kick: the generalised forces of the kicks acting on this sample, or nullptr for none.
    void integrate(State& x, double t, double u, const SubVec& d, const Dynamics& fbAtX, const SubVec* kick) const;
    /// The true plant's step: input v held from the actuator over the sample (lagged from uAt0, its
    /// value at t, when the actuator lags), friction and kicks as generalised forces.
    void integrateTrue(State& x, double t, double v, double uAt0, const SubVec& d, const SubVec* kick) const;
    /// Step 4 for a non-ideal plant: y(t_k) of every lane into seen_.
    void measure();
    /// Step 6's actuator for a non-ideal plant: the input held over the sample from u; sets
    /// uAt0 to the plant's input at t_k and advances the lane's actuator memory to t_{k+1}.
    double actuate(LaneState& ls, double u, double& uAt0) const;
    /// Sample::effectiveMismatch for a non-ideal plant at true state x.
    [[nodiscard]] double missedByModel(const State& x, double u, double uApplied, const SubVec& d, const SubVec& alpha,
                                       const SubVec* kick) const;
    /// A lane's true-plant memory at reset.
    void resetTrueMemory(LaneState& ls) const;
    /// quantum_ from truth_'s encoder resolution.
    void setQuanta();
    /// Step 2 of the order: kInside, or which check x fails (a state index < 2n: divergence;
    /// kEnvelope + i: limit i of the envelope). Kept small and branch-light: it runs every sample.
    [[nodiscard]] int firstOutside(const State& x) const;
    /// Stops the run for the check firstOutside() reported, with the message for people.
    void stopOutside(std::size_t lane, double t, int check);
    void stop(RunStatus status, std::string message);
    /// The envelope's bounds from the settings (after construction and every setConfig).
    void boundEnvelope();

    static constexpr int kInside = -1;
    static constexpr int kEnvelope = kMaxStates;
    /// A limit of the envelope in the form the per-sample check wants: its non-zero weights only.
    struct Limit {
        double bound = 0.0;
        int terms = 0;
        std::array<int, kMaxStates> index{};
        std::array<double, kMaxStates> weight{};
    };

    std::shared_ptr<const Plant> plant_;
    std::vector<std::unique_ptr<SlidingModeController>> controllers_;
    SimulationConfig config_;
    State x0_{};
    int states_ = 0;  // 2n of the plant
    std::span<const EnvelopeLimit> envelope_;
    std::array<Limit, 2 * kMaxSubsystems> limits_{};
    int limitCount_ = 0;
    SimulatorState state_;
    std::vector<ControlOutput> scratch_;
    std::vector<Dynamics> fb_;  // f, b at each lane's x_k: for the law and RK4's first stage
    // The true plant: real_ is false for an ideal one, and the step is then exactly today's.
    TruePlant truth_;
    std::shared_ptr<const Plant> truePlant_;
    bool real_ = false;
    SubVec quantum_{};         // quantisation step of each position coordinate
    std::vector<State> seen_;  // y(t_k) of each lane
    State noise_{};            // this sample's noise draws (shared by every lane)
};

template <typename Sink>
void Simulator::run(double duration, Sink&& sink, const EventLog* events)
{
    std::vector<Sample> rows(lanes());  // once per run: step() itself allocates nothing
    std::size_t next = events ? events->at(state_.sample).first : 0;
    while (state_.status == RunStatus::Running) {
        if (events) {
            const auto& log = events->events();
            for (; next < log.size() && log[next].sample <= state_.sample; ++next)
                if (log[next].sample == state_.sample && !apply(log[next])) return;
        }
        // The same end as the live worker's: the last row is the one at t = duration.
        if (time() > duration + 0.5 * config_.ts) return;
        const std::uint64_t k = state_.sample;
        if (!step(rows)) return;
        if constexpr (std::is_same_v<std::invoke_result_t<Sink&, std::uint64_t, std::span<const Sample>>, bool>) {
            if (!sink(k, std::span<const Sample>(rows))) return;
        } else {
            sink(k, std::span<const Sample>(rows));
        }
    }
}

}  // namespace hsmc::core
