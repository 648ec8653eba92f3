// SPDX-License-Identifier: MIT
#pragma once
// The event log: what changed during a run, stamped by sample index, so a run can be recorded,
// written into a CSV header or a preset, and replayed exactly (the CLI, the lab's replay).
//
// An event with sample k takes effect at the step boundary before sample k: sample k is the first
// computed with it. Events of the same sample apply in log order.
//
// Text form, one event per line (CSV comment headers, presets, the CLI):
//   @<k> edit lanes=<mask> <name>=<value> [<name>=<value> …]
//   @<k> kick joint=<j> size=<value> duration=<seconds>
// <mask> is a bit mask of lanes (1 = lane 0, 2 = lane 1, 3 = both; 0 = the simulation settings);
// a value is a number in its shortest round-trip text, or a word (mismatch=sat).
//
// The names an edit sets (applied all or nothing by Simulator::apply, sim/EventEdits.h):
//   lanes ≠ 0, each lane in the mask: every core::parameterNames() name of the controller
//     (c1.., lambda1.., k, eta, dbar1.., k1, s_scale, p1..p7, y1..y7) and mismatch=sgn|sat|none;
//   lanes = 0, the simulation settings (SimulationConfig):
//     ts=<s>               the sample period; takes effect at this sample, t stays continuous
//     substeps=<1..10000>  RK4 steps per sample
//     integrator=rk4|controlled
//     abs_tol=, rel_tol=   the controlled stepper's tolerances (1e-15 … 1)
//     disturbance=on|off   the mismatched disturbance d_i
//     amplitude=<≥ 0>      its amplitude A: d_i = A·(2r − 1)
//     seed=<whole ≥ 0>     its seed; takes effect at the next reset (never within a run)
//     divergence_limit=    |x_j| beyond it is a divergence
//     angle_limit=<rad>    a link's absolute angle from upright beyond it is a fall (default π/2)
//     track_limit=<m>      the cart beyond ±track_limit is a fall (default 1 m)
//   lanes = 0 too, the true plant (sim/TruePlant.h; every lane meets the same one). From this
//   sample on, unless said otherwise:
//     err.<parameter>=<relative error>  e.g. err.m1=0.1: the plant's m1 is 10 % above the model's
//     fric.v<i>=, fric.c<i>=  viscous b_i and Coulomb F_i along coordinate x_{2i−1} (i = 1..n)
//     fric.v_s=<m/s or rad/s> the Coulomb term's smoothing velocity
//     u_max=<≥ 0>          |applied u| ≤ u_max (0: no limit)
//     lag=<s>              the actuator's time constant τ (0: none)
//     measurement=exact|noise|quantised, sigma<j>= (σ of x_j), counts_per_rev=, counts_per_metre=
//     actuation_delay=, measurement_delay=  (samples, 0..1000) take effect at the next reset: a
//                          delay line does not change length within a run
// A kick (sim/KickPulse.h) pushes every lane's plant with the generalised force size (N·m on a
// joint, N on the cart) along coordinate x_{2j+1} for round(duration / Ts) whole samples from k.
// A value the simulator refuses (unknown name, not a number, out of range) stops a replay with
// a message naming the event; nothing of that event is applied.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hsmc::core {

enum class EventKind {
    Edit,  ///< parameters of the lanes in `lanes` (or simulation settings when lanes == 0)
    Kick,  ///< a generalised force pulse on joint `joint` of every lane's plant
};

/// One parameter set to one value: "c1" = "5.8", "mismatch" = "sat", "amplitude" = "0.05".
struct Assignment {
    std::string name;
    std::string value;
    friend bool operator==(const Assignment&, const Assignment&) = default;
};

struct Event {
    std::uint64_t sample = 0;  ///< takes effect before sample k
    EventKind kind = EventKind::Edit;
    std::uint32_t lanes = 0;          ///< Edit: bit i = lane i; 0 = simulation settings
    std::vector<Assignment> changes;  ///< Edit: what was set, in order
    int joint = 0;                    ///< Kick: generalised coordinate (0-based) the force acts on
    double size = 0.0;                ///< Kick: N·m on a joint, N on a cart
    double duration = 0.0;            ///< Kick: s
    friend bool operator==(const Event&, const Event&) = default;
};

/// The one-line text of e (see above).
[[nodiscard]] std::string toText(const Event& e);
/// Parses one line; nullopt with *why set ("…: what is wrong") when it is not an event.
[[nodiscard]] std::optional<Event> parseEvent(std::string_view line, std::string* why = nullptr);

/// An ordered list of events (by sample; equal samples keep insertion order).
class EventLog {
public:
    /// Appends e, keeping the log ordered by sample (e goes after every event of its sample).
    void add(Event e);
    void clear() { events_.clear(); }
    [[nodiscard]] const std::vector<Event>& events() const { return events_; }
    [[nodiscard]] bool empty() const { return events_.empty(); }
    [[nodiscard]] std::size_t size() const { return events_.size(); }
    /// The events that take effect before sample k: [first, last) indices into events().
    [[nodiscard]] std::pair<std::size_t, std::size_t> at(std::uint64_t k) const;
    /// Only the events before sample k (for "continue from here").
    [[nodiscard]] EventLog before(std::uint64_t k) const;
    friend bool operator==(const EventLog&, const EventLog&) = default;

private:
    std::vector<Event> events_;
};

}  // namespace hsmc::core
