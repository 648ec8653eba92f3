// SPDX-License-Identifier: MIT
#include "sim/SimulationWorker.h"

#include "control/ControllerKind.h"
#include "model/Format.h"
#include "sim/EventEdits.h"
#include "sim/WorkerCommand.h"

#include <boost/lockfree/spsc_queue.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <iterator>
#include <mutex>
#include <span>
#include <thread>

namespace hsmc::core {

namespace {

using namespace std::chrono_literals;

// A ring slot: the frame and the run (epoch) it belongs to, so the owner can skip frames of a run
// it has replaced without the simulation thread ever touching the consumer side of the ring.
struct Slot {
    std::uint64_t epoch = 0;
    SampleFrame frame;
};

struct Mailbox {
    std::uint64_t epoch = 0;  // the run that status, edits and stops belong to
    WorkerReports reports;
};

constexpr auto kStatusPeriod = 250ms;  // "a few times a second"

// Two edits of the same sample with the same changes on different lanes are one event.
bool merge(std::vector<AppliedEdit>& edits, const AppliedEdit& e)
{
    if (edits.empty()) return false;
    AppliedEdit& last = edits.back();
    if (last.event.sample != e.event.sample || last.event.lanes == 0 || e.event.lanes == 0 ||
        (last.event.lanes & e.event.lanes) != 0 || last.event.changes != e.event.changes)
        return false;
    last.event.lanes |= e.event.lanes;
    return true;
}

}  // namespace

bool WorkerReports::empty() const
{
    for (const auto& p : params)
        if (p) return false;
    return !status && edits.empty() && refused.empty() && stops.empty() && !replayedTo;
}

struct SimulationWorker::Impl {
    Impl(std::size_t capacity, RealtimePacer::Clock clock) : ring(capacity), pacer(std::move(clock))
    {
        pending.reserve(64);
        inbox.reserve(64);
        edits.reserve(16);
        thread = std::thread([this] { loop(); });
    }

    ~Impl()
    {
        {
            std::lock_guard lock(mutex);
            quit = true;
            hasPending.store(true, std::memory_order_release);
        }
        cv.notify_one();
        thread.join();
    }

    // ---- owner side -------------------------------------------------------------------------

    void send(WorkerCommand c)
    {
        {
            std::lock_guard lock(mutex);
            if (!coalesce(pending, c)) pending.push_back(std::move(c));
            hasPending.store(true, std::memory_order_release);
        }
        cv.notify_one();
    }

    // ---- simulation thread ------------------------------------------------------------------

    void loop()
    {
        std::unique_lock lock(mutex, std::defer_lock);
        auto nextStatus = std::chrono::steady_clock::now() + kStatusPeriod;
        const auto commandOrQuit = [this] { return !pending.empty() || quit; };
        for (;;) {
            // Step boundary: apply the edits that arrived since the last sample, in order. A step
            // command ends the batch so that "step, edit, step" steps once on each side of the
            // edit; the rest waits in the inbox for the next boundary.
            if (hasPending.load(std::memory_order_acquire)) {
                lock.lock();
                if (inbox.empty()) {
                    inbox.swap(pending);
                } else {
                    inbox.insert(inbox.end(), std::make_move_iterator(pending.begin()),
                                 std::make_move_iterator(pending.end()));
                    pending.clear();
                }
                hasPending.store(false, std::memory_order_relaxed);
                const bool stop = quit;
                lock.unlock();
                if (stop) return;
            }
            while (next < inbox.size() && !stepRequested) std::visit([this](auto& cmd) { apply(cmd); }, inbox[next++]);
            if (next == inbox.size()) {
                inbox.clear();  // keeps its capacity: no allocation next time
                next = 0;
            }
            flushEdits();

            if (!sim || (!running && !stepRequested)) {
                lock.lock();
                cv.wait(lock, commandOrQuit);  // paused: sleep until told otherwise
                lock.unlock();
                continue;
            }

            if (replaying && !replayStep()) continue;

            const double t = sim->time();
            if (duration && t > *duration + 0.5 * sim->config().ts) {
                halt("Reached the duration t = " + num(*duration) + " s");
                continue;
            }

            const bool manual = stepRequested;
            if (!manual && !replaying) {
                const auto wait = pacer.wait(t);
                if (wait > RealtimePacer::Nanos::zero()) {
                    lock.lock();
                    cv.wait_for(lock, wait, commandOrQuit);  // an edit or a pause cuts the wait short
                    lock.unlock();
                    continue;
                }
            }
            // Backpressure: when no sample may be lost (as fast as possible, or a manual step),
            // wait for the owner to drain rather than drop. drainInto() notifies after it pops.
            if ((manual || replaying || pacer.asFastAsPossible()) && ring.write_available() == 0) {
                lock.lock();
                cv.wait(lock, [&] { return commandOrQuit() || ring.write_available() > 0; });
                lock.unlock();
                continue;
            }

            slot.epoch = epoch;
            if (!sim->step(std::span<Sample>(slot.frame.lane, sim->lanes()))) {
                halt(sim->message());
                continue;
            }
            if (!ring.push(slot)) ++dropped;  // real-time rate and the owner is behind: drop, count
            ++produced;
            lastT = t;
            pacer.record(t);

            if (manual) {
                stepRequested = false;
                reportStatus();
            } else if (const auto now = std::chrono::steady_clock::now(); now >= nextStatus) {
                nextStatus = now + kStatusPeriod;
                reportStatus();
            }
        }
    }

    void apply(ReplayCmd& c)
    {
        LoadCmd load{std::move(c.scenario), c.epoch};
        apply(load);
        if (!sim) return;
        replayEvents = std::move(c.events);
        replayNext = 0;
        replayUntil = c.until;
        replayResume = c.resume;
        replaying = true;
        running = true;
        pacer.resetMeter();
        reportStatus();
    }

    // A replay that ends early (a stop, or a new run): the owner still learns it is over.
    void endReplay()
    {
        if (!replaying) return;
        replaying = false;
        const double t = lastT;
        report([&](WorkerReports& r) { r.replayedTo = t; });
    }

    // Before each sample of a replay: the end, or the events stamped with this sample. Returns
    // false when the replay has ended (or an event was refused) and the loop must look again.
    bool replayStep()
    {
        if (sim->time() > replayUntil + 0.5 * sim->config().ts) {
            replaying = false;
            running = replayResume;
            pacer.resync();
            pacer.resetMeter();
            const double t = lastT;
            report([&](WorkerReports& r) {
                r.replayedTo = t;
                for (std::size_t lane = 0; lane < sim->lanes(); ++lane) r.params[lane] = sim->controller(lane).params();
            });
            reportStatus();
            return false;
        }
        const auto& log = replayEvents.events();
        for (; replayNext < log.size() && log[replayNext].sample <= sim->sampleIndex(); ++replayNext) {
            const Event& e = log[replayNext];
            if (e.sample != sim->sampleIndex()) continue;  // history: before this run's first sample
            AppliedEdit applied{sim->time(), e, e.kind == EventKind::Kick ? describeKick(e, sim->plant()) : std::string{}};
            if (!sim->apply(e)) {
                halt(sim->message());
                return false;
            }
            edits.push_back(std::move(applied));
        }
        flushEdits();
        return true;
    }

    void apply(LoadCmd& c)
    {
        epoch = c.epoch;
        replaying = false;
        running = false;
        stepRequested = false;
        produced = dropped = 0;
        lastT = 0.0;
        edits.clear();
        pacer.resync();
        pacer.resetMeter();
        laneNames.clear();
        try {
            sim.emplace(makeSimulator(c.scenario));
            for (const Lane& lane : c.scenario.lanes)
                laneNames.emplace_back(controllerKind(lane.controller).displayName);
        } catch (const std::exception& e) {
            // The owner validated the scenario, so this is a core inconsistency; say so, run nothing.
            sim.reset();
            report(
                [&](WorkerReports& r) { r.stops.emplace_back(std::string("Cannot load the scenario: ") + e.what()); });
        }
        if (sim) {
            report([&](WorkerReports& r) {
                for (std::size_t lane = 0; lane < sim->lanes(); ++lane) r.params[lane] = sim->controller(lane).params();
            });
        }
        reportStatus();
    }

    void apply(RunCmd&)
    {
        if (!sim) return;
        if (replaying) {  // the replay goes on to its end, then runs on
            replayResume = true;
            return;
        }
        running = true;
        pacer.resync();  // paused wall time is not owed to the simulation
        pacer.resetMeter();
        reportStatus();
    }

    void apply(PauseCmd&)
    {
        if (replaying) {  // the replay goes on to its end, then stays paused
            replayResume = false;
            return;
        }
        running = false;
        stepRequested = false;
        pacer.resetMeter();
        reportStatus();
    }

    void apply(StepCmd&)
    {
        if (!sim || replaying) return;
        running = false;
        stepRequested = true;
        pacer.resetMeter();
    }

    void apply(ResetCmd& c)
    {
        epoch = c.epoch;
        replaying = false;
        produced = dropped = 0;
        lastT = 0.0;
        stepRequested = false;
        edits.clear();
        pacer.resync();
        pacer.resetMeter();
        if (sim) sim->reset();
        reportStatus();
    }

    void apply(RateCmd& c)
    {
        pacer.setRate(c.rate);
        reportStatus();
    }

    void apply(DurationCmd& c) { duration = c.seconds; }

    void apply(ParamsCmd& c)
    {
        if (!sim) return;
        for (std::size_t lane = 0; lane < c.lanes.size() && lane < sim->lanes(); ++lane) {
            if (!c.lanes[lane]) continue;
            const ControllerParams before = sim->controller(lane).params();
            try {
                sim->setParams(lane, *c.lanes[lane]);
            } catch (const std::exception& e) {
                refuse(laneNames[lane] + ": edit refused: " + e.what());
            }
            const ControllerParams& now = sim->controller(lane).params();
            report([&](WorkerReports& r) { r.params[lane] = now; });
            record(static_cast<std::uint32_t>(1u << lane), diff(before, now));
        }
    }

    void apply(ConfigCmd& c)
    {
        if (!sim) return;
        const SimulationConfig before = sim->config();
        try {
            sim->setConfig(c.config);  // keeps t continuous when Ts changes
        } catch (const std::exception& e) {
            refuse(std::string("simulation settings refused: ") + e.what());
        }
        record(0, diff(before, sim->config()));
    }

    void apply(TruthCmd& c)
    {
        if (!sim) return;
        const TruePlant before = sim->truth();
        try {
            sim->setTruth(c.truth);  // the delays at the next reset
        } catch (const std::exception& e) {
            refuse(std::string("true plant refused: ") + e.what());
        }
        record(0, diff(before, sim->truth()));
    }

    void apply(KickCmd& c)
    {
        if (!sim) return;
        AppliedEdit a{sim->time(), Event{sim->sampleIndex(), EventKind::Kick, 0, {}, c.joint, c.size, c.duration}, {}};
        // Checked first: a refused kick is reported and the run goes on (a replay refusing it stops).
        if (auto why = sim->checkKick(a.event)) return refuse(*why);
        if (sim->apply(a.event)) edits.push_back({a.t, a.event, describeKick(a.event, sim->plant())});
    }

    // An applied change becomes an event stamped with the sample it takes effect before.
    void record(std::uint32_t lanes, std::vector<Assignment> changes)
    {
        if (changes.empty()) return;  // the same values again: nothing happened
        AppliedEdit e;
        e.t = sim->time();
        e.event.sample = sim->sampleIndex();
        e.event.kind = EventKind::Edit;
        e.event.lanes = lanes;
        e.event.changes = std::move(changes);
        if (!merge(edits, e)) edits.push_back(std::move(e));
    }

    void refuse(std::string why)
    {
        const double t = sim->time();
        report([&](WorkerReports& r) { r.refused.emplace_back(t, std::move(why)); });
    }

    // The edits of this step boundary go to the owner together, merged where they can be.
    void flushEdits()
    {
        if (edits.empty()) return;
        report([&](WorkerReports& r) {
            for (AppliedEdit& e : edits) {
                if (e.event.kind == EventKind::Edit) e.text = describe(e.event, laneNames);
                r.edits.push_back(std::move(e));
            }
        });
        edits.clear();
    }

    void halt(std::string message)
    {
        endReplay();
        running = false;
        stepRequested = false;
        pacer.resetMeter();
        report([&](WorkerReports& r) { r.stops.push_back(std::move(message)); });
        reportStatus();
    }

    void reportStatus()
    {
        WorkerStatus s;
        s.running = running;
        s.simTime = lastT;
        s.realTimeFactor = pacer.realTimeFactor();
        s.rate = pacer.rate();
        s.dropped = dropped;
        s.produced = produced;
        report([&](WorkerReports& r) { r.status = s; });
    }

    template <typename F>
    void report(F&& fill)
    {
        std::lock_guard lock(reportMutex);
        if (mailbox.epoch != epoch) {
            // Whatever is still waiting belongs to a run the owner has replaced (parameters are
            // the simulator's current ones whatever the run: they stay).
            auto params = mailbox.reports.params;
            mailbox.reports = WorkerReports{};
            mailbox.reports.params = params;
            mailbox.epoch = epoch;
        }
        fill(mailbox.reports);
    }

    // Shared between the threads. mutex/cv guard pending and quit; the ring is lock-free.
    std::mutex mutex;
    std::condition_variable cv;
    std::vector<WorkerCommand> pending;
    bool quit = false;
    std::atomic<bool> hasPending{false};  // lets the simulation thread skip the mutex when nothing arrived
    boost::lockfree::spsc_queue<Slot> ring;
    std::mutex reportMutex;
    Mailbox mailbox;

    // The owner's own: the run it has asked for last (frames and reports of older runs are dropped).
    std::uint64_t ownerEpoch = 0;

    // The simulation thread's own copies; only that thread touches these.
    std::vector<WorkerCommand> inbox;
    std::size_t next = 0;  // first command of inbox not yet applied
    std::optional<Simulator> sim;
    std::vector<std::string> laneNames;
    std::vector<AppliedEdit> edits;  // applied at this step boundary, not yet reported
    RealtimePacer pacer;
    bool running = false;
    bool stepRequested = false;
    // A replay in progress ("continue from here"): its events, the next one, where it ends.
    bool replaying = false;
    EventLog replayEvents;
    std::size_t replayNext = 0;
    double replayUntil = 0.0;
    bool replayResume = false;
    std::optional<double> duration;
    std::uint64_t epoch = 0;
    std::uint64_t produced = 0;
    std::uint64_t dropped = 0;
    double lastT = 0.0;
    Slot slot;

    std::thread thread;  // last: started once everything above exists
};

SimulationWorker::SimulationWorker(std::size_t capacity, RealtimePacer::Clock clock)
    : impl_(std::make_unique<Impl>(capacity < 1 ? 1 : capacity, std::move(clock)))
{
}

SimulationWorker::~SimulationWorker() = default;  // ~Impl stops and joins the thread

std::optional<std::string> SimulationWorker::load(const Scenario& s)
{
    if (auto why = validate(s)) return why;
    if (s.lanes.size() > kLabLanes)
        return "the live simulation runs at most " + num(static_cast<int>(kLabLanes)) + " lanes side by side, not " +
               num(static_cast<int>(s.lanes.size()));
    impl_->send(LoadCmd{s, ++impl_->ownerEpoch});
    return std::nullopt;
}

std::optional<std::string> SimulationWorker::replay(const Scenario& s, const EventLog& events, double until,
                                                    bool resume)
{
    if (!std::isfinite(until) || until < 0.0) return "the time to continue from must be a finite time ≥ 0 s";
    if (auto why = validate(s)) return why;
    if (s.lanes.size() > kLabLanes)
        return "the live simulation runs at most " + num(static_cast<int>(kLabLanes)) + " lanes side by side, not " +
               num(static_cast<int>(s.lanes.size()));
    impl_->send(ReplayCmd{s, events, until, resume, ++impl_->ownerEpoch});
    return std::nullopt;
}

void SimulationWorker::run()
{
    impl_->send(RunCmd{});
}

void SimulationWorker::pause()
{
    impl_->send(PauseCmd{});
}

void SimulationWorker::stepOnce()
{
    impl_->send(StepCmd{});
}

void SimulationWorker::reset()
{
    impl_->send(ResetCmd{++impl_->ownerEpoch});
}

void SimulationWorker::setRate(double rate)
{
    if (std::isfinite(rate)) impl_->send(RateCmd{rate});
}

void SimulationWorker::setDuration(std::optional<double> seconds)
{
    if (seconds && !(std::isfinite(*seconds) && *seconds > 0.0)) seconds.reset();
    impl_->send(DurationCmd{seconds});
}

void SimulationWorker::setParams(const LaneParams& params)
{
    impl_->send(ParamsCmd{params});
}

void SimulationWorker::setParams(std::size_t lane, const ControllerParams& params)
{
    if (lane >= kLabLanes) return;
    LaneParams lanes;
    lanes[lane] = params;
    setParams(lanes);
}

void SimulationWorker::setConfig(const SimulationConfig& config)
{
    impl_->send(ConfigCmd{config});
}

void SimulationWorker::setTruth(const TruePlant& truth)
{
    impl_->send(TruthCmd{truth});
}

void SimulationWorker::kick(int joint, double size, double duration)
{
    impl_->send(KickCmd{joint, size, duration});
}

std::size_t SimulationWorker::drainInto(void (*fn)(void*, const SampleFrame&), void* ctx)
{
    std::size_t delivered = 0;
    const std::uint64_t current = impl_->ownerEpoch;
    const std::size_t popped = impl_->ring.consume_all([&](const Slot& s) {
        if (s.epoch != current) return;  // a run replaced by load()/reset()
        fn(ctx, s.frame);
        ++delivered;
    });
    if (popped > 0) {
        // The simulation thread may be waiting for room (as fast as possible); taking the mutex
        // orders this wake-up after its check of the ring, so it cannot be lost (locked, let go).
        (void)std::lock_guard<std::mutex>{impl_->mutex};
        impl_->cv.notify_one();
    }
    return delivered;
}

WorkerReports SimulationWorker::takeReports()
{
    Mailbox box;
    {
        std::lock_guard lock(impl_->reportMutex);
        if (impl_->mailbox.reports.empty()) return {};
        box = std::move(impl_->mailbox);
        impl_->mailbox = Mailbox{};
        impl_->mailbox.epoch = box.epoch;
    }
    if (box.epoch == impl_->ownerEpoch) return std::move(box.reports);
    // Status, edits and stops of a replaced run; the parameters are the simulator's current ones.
    WorkerReports r;
    r.params = box.reports.params;
    return r;
}

}  // namespace hsmc::core
