// SPDX-License-Identifier: MIT
#pragma once
// SimulationBridge: the GUI thread's handle on the simulation thread.
//
// Who calls what, from where:
// - Every public member function is called from the GUI thread only (the thread that owns the
//   bridge). None of them blocks on the simulation, except the destructor, which stops and joins
//   the worker.
// - Edits (load, run/pause/step/reset, setParameter, …) become Commands (a std::variant) appended
//   to a pending list under a short mutex; the worker drains the list at a step boundary — before
//   a sample, never inside one — and for repeated edits of the same value the latest wins. The
//   GUI never writes memory the worker reads, and the worker never writes memory the GUI reads,
//   except through that list and the sample ring.
// - Samples travel back through a fixed-capacity lock-free single-producer/single-consumer ring
//   (boost::lockfree::spsc_queue) of SamplePair, one per control sample; the GUI drains it on its
//   frame timer with drain(). When the ring is full at a real-time rate, the worker drops the
//   sample and counts it (status().dropped); at "as fast as possible" it waits for room instead,
//   so no sample is lost.
// - Everything else the worker reports (status, applied parameters, edit marks, stops) goes into a
//   small mailbox under its own short mutex (latest status and parameters win; edit marks and stops
//   are kept in order). A GUI-thread timer of the bridge empties it every ~20 ms and emits the
//   signals from the GUI thread: at most one batch per frame, never one per sample, and no Qt call
//   is ever made from the worker. Reports of a run the GUI has since replaced (load/reset) are
//   dropped, so after cleared() no signal or sample of the old run arrives.
#include "sim/Sample.h"
#include "sim/Scenario.h"

#include <QObject>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>

class QTimer;

namespace hsmc::ui {

/// Sample k of both controllers: lane 0 HRSMC, lane 1 HRFSMC.
struct SamplePair {
    core::Sample lane[2];
};

/// Which controller an edit applies to.
enum class Target { Both, Hrsmc, Hrfsmc };

struct BridgeStatus {
    bool running = false;         ///< advancing (not paused, not stopped)
    double simTime = 0.0;         ///< s
    double realTimeFactor = 0.0;  ///< simulated seconds per wall second, measured over the last ~0.5 s
    double rate = 1.0;            ///< requested rate; 0 = as fast as possible
    std::uint64_t dropped = 0;    ///< samples dropped because the ring was full (since load/reset)
    std::uint64_t produced = 0;   ///< samples produced since load/reset
};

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

    /// Moves every sample waiting in the ring into sink(const SamplePair&); returns how many.
    /// Call it from the GUI thread (the ring's only consumer), typically once per frame.
    template <typename Sink>
    std::size_t drain(Sink&& sink);

    /// The scenario as the GUI last sent it (initial load plus every accepted edit).
    [[nodiscard]] const core::Scenario& scenario() const { return scenario_; }
    /// The parameters the simulation last reported as applied, per lane (0 HRSMC, 1 HRFSMC).
    [[nodiscard]] const core::ControllerParams& appliedParams(int lane) const { return applied_[lane]; }
    [[nodiscard]] const BridgeStatus& status() const { return status_; }

signals:
    /// The worker applied edits; params are what the simulator now holds (one per lane per report batch).
    void paramsApplied(int lane, const hsmc::core::ControllerParams& params);
    /// An edit took effect at simulated time t (for a mark on the time axis).
    void editApplied(double t, const QString& what);
    /// A few times a second while running, and on every run/pause/reset.
    void statusChanged(const hsmc::ui::BridgeStatus& status);
    /// The run stopped by itself: diverged, singular law, or the duration was reached.
    void stopped(const QString& message);
    /// load() or reset() took effect: the GUI should clear its plot buffers.
    void cleared();

private:
    struct Worker;
    std::size_t drainInto(void (*fn)(void*, const SamplePair&), void* ctx);
    void takeReports();  // GUI thread: empties the worker's mailbox and emits the signals
    bool editLanes(Target target, QString* error, const std::string& what,
                   const std::function<std::optional<std::string>(core::ControllerParams&)>& edit);

    std::unique_ptr<Worker> worker_;
    QTimer* reportTimer_ = nullptr;
    core::Scenario scenario_;
    core::ControllerParams applied_[2];
    BridgeStatus status_;
    bool loaded_ = false;
    std::uint64_t epoch_ = 0;  // bumped by load()/reset(): samples and reports of older runs are dropped
};

template <typename Sink>
std::size_t SimulationBridge::drain(Sink&& sink)
{
    return drainInto([](void* ctx, const SamplePair& p) { (*static_cast<std::remove_reference_t<Sink>*>(ctx))(p); },
                     const_cast<void*>(static_cast<const void*>(&sink)));
}

}  // namespace hsmc::ui

Q_DECLARE_METATYPE(hsmc::core::ControllerParams)
Q_DECLARE_METATYPE(hsmc::ui::BridgeStatus)
