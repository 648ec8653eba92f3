// SPDX-License-Identifier: MIT
#pragma once
// SimulationWorker: a Simulator on a thread of its own, paced against the wall clock, steered by
// commands and read through a sample ring and a mailbox. Qt-free: the lab's SimulationBridge
// (ui/bridge) is a thin QObject around it; a test or another front end can drive it directly.
//
// Who calls what, from where:
// - One thread owns the worker (the lab's GUI thread): every public member function is called
//   from that owner thread only. None of them blocks on the simulation, except the destructor,
//   which stops and joins the simulation thread.
// - Edits (load, run/pause/step/reset, setParams, …) become Commands (a std::variant) appended to
//   a pending list under a short mutex; the simulation thread drains the list at a step boundary —
//   before a sample, never inside one — and for repeated edits of the same value the latest wins.
//   The owner never writes memory the simulation thread reads, and the simulation thread never
//   writes memory the owner reads, except through that list, the sample ring and the mailbox.
// - Samples travel back through a fixed-capacity lock-free single-producer/single-consumer ring
//   (boost::lockfree::spsc_queue) of SampleFrame, one per control sample; the owner drains it with
//   drain(), typically once per frame. When the ring is full at a real-time rate the simulation
//   thread drops the sample and counts it (WorkerStatus::dropped); at "as fast as possible" or
//   for a manual step it waits for room instead, so no sample is lost.
// - Everything else the simulation reports (status, applied parameters, applied edits as events
//   of the event log, stops) goes into a small mailbox under its own short mutex (latest status and
//   parameters win; edits and stops are kept in order); the owner empties it with takeReports().
//   Samples and reports of a run the owner has since replaced (load/reset) are dropped, so after
//   load() or reset() returns nothing of the old run arrives. The simulation thread never calls
//   the owner back.
#include "control/ControllerParams.h"
#include "sim/EventLog.h"
#include "sim/RealtimePacer.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hsmc::core {

/// Sample k of every lane the worker runs (lane i of the loaded scenario in lane[i]).
struct SampleFrame {
    Sample lane[kLabLanes];
};

struct WorkerStatus {
    bool running = false;         ///< advancing (not paused, not stopped)
    double simTime = 0.0;         ///< t of the last sample produced, s
    double realTimeFactor = 0.0;  ///< simulated seconds per wall second over the last ~0.5 s
    double rate = 1.0;            ///< requested rate; 0 = as fast as possible
    std::uint64_t dropped = 0;    ///< samples dropped because the ring was full (since load/reset)
    std::uint64_t produced = 0;   ///< samples produced since load/reset
};

/// An edit (or a kick) the simulation applied: as an event of the event log (stamped with the index
/// of the sample it took effect before; only the names and lanes that changed) and in words.
struct AppliedEdit {
    double t = 0.0;  ///< time of the sample it took effect before, s
    Event event;
    std::string text;  ///< for people, e.g. "HRSMC: k = 7.25" or "simulation: ts = 0.002"
};

/// What the simulation has to tell since the owner last looked.
struct WorkerReports {
    std::optional<WorkerStatus> status;                             ///< the latest
    std::array<std::optional<ControllerParams>, kLabLanes> params;  ///< what each lane now holds
    std::vector<AppliedEdit> edits;                                 ///< in the order applied
    std::vector<std::pair<double, std::string>> refused;            ///< edits the simulator refused (t, why)
    std::vector<std::string> stops;                                 ///< why the run stopped, in order
    /// A replay (SimulationWorker::replay) has published its last sample, at this t.
    std::optional<double> replayedTo;
    [[nodiscard]] bool empty() const;
};

class SimulationWorker {
public:
    /// capacity: ring size in frames (default: 16 s at 1 kHz). clock: the pacer's wall clock.
    explicit SimulationWorker(std::size_t capacity = 16384, RealtimePacer::Clock clock = &RealtimePacer::steadyNow);
    ~SimulationWorker();  ///< stops and joins the simulation thread
    SimulationWorker(const SimulationWorker&) = delete;
    SimulationWorker& operator=(const SimulationWorker&) = delete;

    /// Replaces the run: plant, lanes, x0, settings; t = 0, paused. The duration and rate stay.
    /// Returns why s cannot run (invalid, or more lanes than kLabLanes), sending nothing.
    [[nodiscard]] std::optional<std::string> load(const Scenario& s);
    /// "Continue from here": replaces the run as load(s) does, then re-simulates it as fast as
    /// possible — every sample published, nothing dropped — applying the events of `events` at
    /// their samples, until the sample at t = until has been published; then pauses, or runs on
    /// at the set rate when resume. The replayed events are reported as applied edits (so the
    /// owner records them again) and WorkerReports::replayedTo says when it is done. Deterministic:
    /// the samples equal those of the live run the events were recorded from. Returns why it cannot
    /// (as load(), or an until that is not a finite time ≥ 0), sending nothing.
    [[nodiscard]] std::optional<std::string> replay(const Scenario& s, const EventLog& events, double until,
                                                    bool resume);
    void run();       ///< start or resume (after a stop: reports the stop again)
    void pause();     ///< stop advancing
    void stepOnce();  ///< advance exactly one control sample, then stay paused
    /// Back to t = 0, x0, the parameters as edited, the disturbance reseeded; keeps running if it was.
    void reset();
    /// Pacing: RealtimePacer's 0.1 … 10 × real time, or 0 for as fast as possible.
    void setRate(double rate);
    /// Stop by itself after publishing the sample at t = seconds (nullopt: run until paused).
    void setDuration(std::optional<double> seconds);
    /// New parameters for the lanes given (nullopt: unchanged), applied together at the next step
    /// boundary, so an edit of both lanes is one event (the owner validates; a value the simulator
    /// refuses is reported in WorkerReports::refused and changes nothing).
    using LaneParams = std::array<std::optional<ControllerParams>, kLabLanes>;
    void setParams(const LaneParams& params);
    void setParams(std::size_t lane, const ControllerParams& params);
    /// New simulation settings (Ts takes effect at the next sample with t continuous; a new seed
    /// at the next reset or load). Validated by the simulator as setParams.
    void setConfig(const SimulationConfig& config);
    /// A new true plant (Simulator::setTruth: live, the delays at the next reset). Validated by
    /// the simulator as setParams.
    void setTruth(const TruePlant& truth);
    /// Kicks every lane's plant (sim/KickPulse.h): a generalised force `size` (N·m on a joint, N on
    /// the cart) along coordinate `joint` for `duration` s, from the next sample on, the same sample
    /// for every lane. Reported as an applied edit whose event is the kick (stamped with that
    /// sample) or, when the simulator refuses it (a joint the plant lacks, a bad size or
    /// duration), in WorkerReports::refused; a refused kick does not stop the run.
    void kick(int joint, double size, double duration);

    /// Moves every waiting frame of the current run into sink(const SampleFrame&); returns how
    /// many. The owner thread is the ring's only consumer.
    template <typename Sink>
    std::size_t drain(Sink&& sink);
    /// Empties the mailbox: the reports of the current run (parameters whatever the run).
    [[nodiscard]] WorkerReports takeReports();

private:
    struct Impl;
    std::size_t drainInto(void (*fn)(void*, const SampleFrame&), void* ctx);
    std::unique_ptr<Impl> impl_;
};

template <typename Sink>
std::size_t SimulationWorker::drain(Sink&& sink)
{
    using S = std::remove_reference_t<Sink>;
    return drainInto([](void* ctx, const SampleFrame& f) { (*static_cast<S*>(ctx))(f); },
                     const_cast<void*>(static_cast<const void*>(&sink)));
}

}  // namespace hsmc::core
