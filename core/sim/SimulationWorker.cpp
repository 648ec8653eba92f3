// SPDX-License-Identifier: MIT
#include "sim/SimulationWorker.h"

#include "sim/WorkerImpl.h"

namespace hsmc::core {

using namespace std::chrono_literals;
using worker::kStatusPeriod;
using worker::Mailbox;
using worker::Slot;

bool WorkerReports::empty() const
{
    for (const auto& p : params)
        if (p) return false;
    return !status && edits.empty() && refused.empty() && stops.empty() && !replayedTo;
}

void SimulationWorker::Impl::loop()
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
        // Backpressure: when no sample may be lost (as fast as possible, a manual step, a replay,
        // or the backlog those leave in the ring), wait for the owner to drain rather than drop.
        // drainInto() notifies after it pops.
        if (backlog && ring.write_available() >= ringCapacity / 2) backlog = false;
        if ((manual || replaying || backlog || pacer.asFastAsPossible()) && ring.write_available() == 0) {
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

void SimulationWorker::Impl::reportStatus()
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
