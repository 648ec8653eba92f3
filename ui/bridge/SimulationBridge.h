// SPDX-License-Identifier: MIT
#pragma once
// SimulationBridge: the GUI thread's handle on the simulation thread — a thin QObject around
// core::SimulationWorker (core/sim/SimulationWorker.h), which owns the thread, the command queue,
// the sample ring and the mailbox and documents the thread model in full.
//
// Who calls what, from where:
// - Every public member function is called from the GUI thread only (the thread that owns the
//   bridge). None of them blocks on the simulation, except the destructor, which stops and joins
//   the worker.
// - Edits (load, run/pause/step/reset, setParameter, …) are validated here and become commands
//   of the worker, drained by the simulation thread at a step boundary (latest value wins). The
//   GUI never writes memory the simulation thread reads, and the other way round, except through
//   the worker's command list, sample ring and mailbox.
// - Samples: the GUI drains the worker's lock-free ring on its frame timer with drain() (full
//   ring at a real-time rate: dropped and counted in status().dropped; as fast as possible: the
//   worker waits, nothing is lost).
// - Everything else the worker reports (status, applied parameters, applied edits as events,
//   stops) waits in its mailbox; a GUI-thread timer of the bridge empties it every ~20 ms and
//   emits the signals from the GUI thread: at most one batch per frame, never one per sample, and
//   no Qt call is ever made from the simulation thread. Reports of a run the GUI has since
//   replaced (load/reset) are dropped, so after cleared() no signal or sample of the old run
//   arrives.
#include "sim/EventLog.h"
#include "sim/Sample.h"
#include "sim/Scenario.h"
#include "sim/SimulationWorker.h"

#include <QObject>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

class QTimer;

namespace hsmc::ui {

/// Sample k of both lanes: lane 0 (by default HRSMC), lane 1 (HRFSMC).
using SamplePair = core::SampleFrame;

/// Which lanes an edit applies to: both, lane 0 only, lane 1 only.
enum class Target { Both, Hrsmc, Hrfsmc };

/// running, simTime, realTimeFactor, rate, dropped, produced (core::WorkerStatus).
using BridgeStatus = core::WorkerStatus;

class SimulationBridge : public QObject {
    Q_OBJECT
public:
    /// capacity: ring size in SamplePairs (default: 16 s at 1 kHz).
    explicit SimulationBridge(QObject* parent = nullptr, std::size_t capacity = 16384);
    ~SimulationBridge() override;  ///< stops and joins the simulation thread

    /// Replaces plant, parameters, x0 and settings; resets to t = 0 and pauses. Emits cleared()
    /// before returning. The duration mode (setDuration) and the rate are kept.
    /// Returns false (and changes nothing) with *error set when s is not valid.
    bool load(const core::Scenario& s, QString* error = nullptr);

    /// "Continue from here": replaces the run with start (emits cleared() before returning, with
    /// scenario() = start) and re-simulates it as fast as possible through events up to the sample
    /// at t = until — every sample arrives through drain(), every replayed event through
    /// eventApplied/editApplied, and scenario() follows the events — then emits replayed(t) and
    /// pauses, or runs on when resume. Deterministic: the samples are the recorded run's.
    /// Returns false (changing nothing) with *error set when it cannot.
    bool replay(const core::Scenario& start, const core::EventLog& events, double until, bool resume,
                QString* error = nullptr);
    /// True from replay() until replayed() (or the next load/reset).
    [[nodiscard]] bool replaying() const { return replaying_; }

    void run();  ///< start or resume at the current rate (after a stop: stops again, same message)
    void pause();
    void stepOnce();  ///< advance exactly one control sample, then stay paused
    /// Back to t = 0, x0, same parameters, disturbance reseeded; clears the ring (emits cleared()
    /// before returning). Keeps running if it was running.
    void reset();

    /// Pacing: 0.1 … 10 × real time, or 0 for as fast as possible.
    void setRate(double rate);
    /// Stop by itself at t = seconds, after publishing the sample at t = seconds (nullopt: run
    /// until paused). Also becomes scenario().duration.
    void setDuration(std::optional<double> seconds);

    /// A named controller parameter (core::parameterNames) for one or both controllers.
    /// Validated here first: returns false with *error set, sending nothing, when refused.
    bool setParameter(Target target, const std::string& name, double value, QString* error = nullptr);
    bool setFuzzy(Target target, const core::FuzzyParams& fuzzy, QString* error = nullptr);
    void setMismatch(Target target, core::MismatchTerm term);
    /// Ts, substeps, integrator, disturbance on/amplitude/seed. Validated as above. Ts takes effect
    /// at the next sample (t stays continuous); a new seed at the next reset()/load().
    bool setSimulation(const core::SimulationConfig& config, QString* error = nullptr);
    /// The true plant every lane meets (core::Simulator::setTruth: live from the next sample,
    /// the delays at the next reset()). Validated as above.
    bool setTruePlant(const core::TruePlant& truth, QString* error = nullptr);
    /// Kicks both lanes' plants at the next sample, the same sample for both (core/sim/KickPulse.h):
    /// a generalised force `size` (N·m on a joint, N on the cart) along coordinate `joint` for
    /// `duration` s. Validated here first: returns false with *error set, sending nothing, when
    /// the plant has no such joint or the size or duration is not usable. The applied kick comes
    /// back as eventApplied / editApplied, stamped with the sample it acted from.
    bool kick(int joint, double size, double duration, QString* error = nullptr);

    /// Moves every sample waiting in the ring into sink(const SamplePair&); returns how many.
    /// Call it from the GUI thread (the ring's only consumer), typically once per frame.
    template <typename Sink>
    std::size_t drain(Sink&& sink)
    {
        return worker_->drain(std::forward<Sink>(sink));
    }

    /// The scenario as the GUI last sent it (initial load plus every accepted edit).
    [[nodiscard]] const core::Scenario& scenario() const { return scenario_; }
    /// The parameters the simulator holds, as it last reported them after a load or an edit, per
    /// lane (0 HRSMC, 1 HRFSMC): what runs, which may differ from scenario() while an edit travels.
    [[nodiscard]] const core::ControllerParams& appliedParams(int lane) const { return applied_[lane]; }
    [[nodiscard]] const BridgeStatus& status() const { return status_; }

signals:
    /// The worker applied edits; params are what the simulator now holds (one per lane per report batch).
    void paramsApplied(int lane, const hsmc::core::ControllerParams& params);
    /// An edit took effect at simulated time t: in words (for a mark on the time axis), e.g.
    /// "HRSMC: k = 7.25", or "… refused: why" when the simulator refused it.
    void editApplied(double t, const QString& what);
    /// The same applied edit as an event of the event log (sample index, lane mask, only the names
    /// that changed), for the recorder, the CSV header and replay; emitted before editApplied.
    /// Not emitted for a refused edit.
    void eventApplied(double t, const hsmc::core::Event& event);
    /// A few times a second while running, and on every run/pause/reset.
    void statusChanged(const hsmc::ui::BridgeStatus& status);
    /// The run stopped by itself: diverged, fell, singular law, or the duration was reached.
    void stopped(const QString& message);
    /// load() or reset() took effect: the GUI should clear its plot buffers.
    void cleared();
    /// A replay() has delivered its last sample, at t (scenario() holds the values in force then).
    void replayed(double t);

private:
    void takeReports();  // GUI thread: empties the worker's mailbox and emits the signals
    bool editLanes(Target target, QString* error,
                   const std::function<std::optional<std::string>(core::ControllerParams&)>& edit);

    std::unique_ptr<core::SimulationWorker> worker_;
    QTimer* reportTimer_ = nullptr;
    core::Scenario scenario_;
    core::ControllerParams applied_[2];
    BridgeStatus status_;
    bool loaded_ = false;
    bool replaying_ = false;
};

}  // namespace hsmc::ui

Q_DECLARE_METATYPE(hsmc::core::ControllerParams)
Q_DECLARE_METATYPE(hsmc::ui::BridgeStatus)
Q_DECLARE_METATYPE(hsmc::core::Event)
