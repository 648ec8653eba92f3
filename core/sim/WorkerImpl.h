// SPDX-License-Identifier: MIT
#pragma once
// The inside of SimulationWorker (sim/SimulationWorker.h has the thread model): shared between
// SimulationWorker.cpp (the owner's side, the simulation thread's loop, the reports) and
// WorkerApply.cpp (what each command does on the simulation thread). Not for other callers.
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

namespace worker {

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

inline constexpr auto kStatusPeriod = 250ms;  // "a few times a second"
}  // namespace worker

struct SimulationWorker::Impl {
    Impl(std::size_t capacity, RealtimePacer::Clock clock)
        : ring(capacity), ringCapacity(capacity), pacer(std::move(clock))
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

    void loop();
    void apply(ReplayCmd& c);

    // A replay that ends early (a stop, or a new run): the owner still learns it is over.
    void endReplay();

    // Before each sample of a replay: the end, or the events stamped with this sample. Returns
    // false when the replay has ended (or an event was refused) and the loop must look again.
    bool replayStep();
    void apply(LoadCmd& c);
    void apply(RunCmd&);
    void apply(PauseCmd&);
    void apply(StepCmd&);
    void apply(ResetCmd& c);
    void apply(RateCmd& c);
    void apply(DurationCmd& c) { duration = c.seconds; }

    void apply(ParamsCmd& c);
    void apply(ConfigCmd& c);
    void apply(TruthCmd& c);
    void apply(KickCmd& c);

    // An applied change becomes an event stamped with the sample it takes effect before.
    void record(std::uint32_t lanes, std::vector<Assignment> changes);
    void refuse(std::string why);

    // The edits of this step boundary go to the owner together, merged where they can be.
    void flushEdits();
    void halt(std::string message);
    void reportStatus();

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
    boost::lockfree::spsc_queue<worker::Slot> ring;
    std::size_t ringCapacity;
    std::mutex reportMutex;
    worker::Mailbox mailbox;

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
    // Samples left in the ring by a run as fast as possible or a replay: when the rate becomes a
    // real-time one, the owner takes them before any new sample may be dropped for want of room.
    bool backlog = false;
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
    worker::Slot slot;

    std::thread thread;  // last: started once everything above exists
};

}  // namespace hsmc::core
