// SPDX-License-Identifier: MIT
#include "SimulationBridge.h"

#include "RealtimePacer.h"
#include "model/Format.h"

#include <QMetaType>
#include <QTimer>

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
#include <utility>
#include <variant>
#include <vector>

namespace hsmc::ui {

namespace {

using namespace std::chrono_literals;

// The commands the GUI sends. Each carries a complete value (never a delta), so applying only the
// latest of a burst gives the same result as applying all of them.
struct LoadCmd {
    core::Scenario scenario;
    std::uint64_t epoch;
};
struct RunCmd {};
struct PauseCmd {};
struct StepCmd {};
struct ResetCmd {
    std::uint64_t epoch;
};
struct RateCmd {
    double rate;
};
struct DurationCmd {
    std::optional<double> seconds;
};
struct ParamsCmd {
    int lane;
    core::ControllerParams params;
    std::string what;
};
struct ConfigCmd {
    core::SimulationConfig config;
    std::string what;
};
using Command = std::variant<LoadCmd, RunCmd, PauseCmd, StepCmd, ResetCmd, RateCmd, DurationCmd, ParamsCmd, ConfigCmd>;

// A ring slot: the sample pair and the run (epoch) it belongs to, so the GUI can skip samples of
// a run it has replaced without the worker ever touching the consumer side of the ring.
struct Slot {
    std::uint64_t epoch = 0;
    SamplePair pair;
};

// What the worker has to tell the GUI since the GUI last looked.
struct Reports {
    std::uint64_t epoch = 0;  // run that status, edits and stops belong to
    std::optional<BridgeStatus> status;
    std::optional<core::ControllerParams> params[2];
    std::vector<std::pair<double, std::string>> edits;
    std::vector<std::string> stops;
};

constexpr auto kStatusPeriod = 250ms;  // "a few times a second"
constexpr int kReportPollMs = 20;      // about one frame

std::string laneName(int lane)
{
    return lane == 0 ? "HRSMC" : "HRFSMC";
}

}  // namespace

struct SimulationBridge::Worker {
    explicit Worker(std::size_t capacity) : ring(capacity)
    {
        pending.reserve(64);
        inbox.reserve(64);
        thread = std::thread([this] { loop(); });
    }

    ~Worker()
    {
        {
            std::lock_guard lock(mutex);
            quit = true;
            hasPending.store(true, std::memory_order_release);
        }
        cv.notify_one();
        thread.join();
    }

    // ---- GUI side (called from the GUI thread only) -------------------------------------------

    void send(Command c)
    {
        {
            std::lock_guard lock(mutex);
            if (!coalesce(c)) pending.push_back(std::move(c));
            hasPending.store(true, std::memory_order_release);
        }
        cv.notify_one();
    }

    // Latest value wins: an edit replaces a not-yet-drained edit of the same kind (and lane), as
    // long as no command whose order matters (load, run, pause, step, reset) lies between them.
    bool coalesce(Command& c)
    {
        for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
            const bool ordered = std::holds_alternative<LoadCmd>(*it) || std::holds_alternative<RunCmd>(*it) ||
                                 std::holds_alternative<PauseCmd>(*it) || std::holds_alternative<StepCmd>(*it) ||
                                 std::holds_alternative<ResetCmd>(*it);
            if (ordered) return false;
            if (it->index() != c.index()) continue;
            if (auto* p = std::get_if<ParamsCmd>(&c); p && std::get<ParamsCmd>(*it).lane != p->lane) continue;
            *it = std::move(c);
            return true;
        }
        return false;
    }

    // ---- worker thread ----------------------------------------------------------------------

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

            if (!sim || (!running && !stepRequested)) {
                lock.lock();
                cv.wait(lock, commandOrQuit);  // paused: sleep until told otherwise
                lock.unlock();
                continue;
            }

            const double t = sim->time();
            if (duration && t > *duration + 0.5 * sim->config().ts) {
                halt("Reached the duration t = " + core::num(*duration) + " s");
                continue;
            }

            const bool manual = stepRequested;
            if (!manual) {
                const auto wait = pacer.wait(t);
                if (wait > RealtimePacer::Nanos::zero()) {
                    lock.lock();
                    cv.wait_for(lock, wait, commandOrQuit);  // an edit or a pause cuts the wait short
                    lock.unlock();
                    continue;
                }
            }
            // Backpressure: when no sample may be lost (as fast as possible, or a manual step),
            // wait for the GUI to drain rather than drop. drain() notifies after it pops.
            if ((manual || pacer.asFastAsPossible()) && ring.write_available() == 0) {
                lock.lock();
                cv.wait(lock, [&] { return commandOrQuit() || ring.write_available() > 0; });
                lock.unlock();
                continue;
            }

            slot.epoch = epoch;
            if (!sim->step(std::span<core::Sample>(slot.pair.lane, 2))) {
                halt(sim->message());
                continue;
            }
            if (!ring.push(slot)) ++dropped;  // real-time rate and the GUI is behind: drop, count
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

    void apply(LoadCmd& c)
    {
        epoch = c.epoch;
        running = false;
        stepRequested = false;
        produced = dropped = 0;
        lastT = 0.0;
        pacer.resync();
        pacer.resetMeter();
        try {
            sim.emplace(core::makeSimulator(c.scenario));
        } catch (const std::exception& e) {
            // The GUI validated the scenario, so this is a core inconsistency; say so, run nothing.
            sim.reset();
            report([&](Reports& r) { r.stops.emplace_back(std::string("Cannot load the scenario: ") + e.what()); });
        }
        if (sim) {
            report([&](Reports& r) {
                for (int lane = 0; lane < 2; ++lane) r.params[lane] = sim->controller(lane).params();
            });
        }
        reportStatus();
    }

    void apply(RunCmd&)
    {
        if (!sim) return;
        running = true;
        pacer.resync();  // paused wall time is not owed to the simulation
        pacer.resetMeter();
        reportStatus();
    }

    void apply(PauseCmd&)
    {
        running = false;
        stepRequested = false;
        pacer.resetMeter();
        reportStatus();
    }

    void apply(StepCmd&)
    {
        if (!sim) return;
        running = false;
        stepRequested = true;
        pacer.resetMeter();
    }

    void apply(ResetCmd& c)
    {
        epoch = c.epoch;
        produced = dropped = 0;
        lastT = 0.0;
        stepRequested = false;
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
        std::string what = std::move(c.what);
        try {
            sim->setParams(static_cast<std::size_t>(c.lane), c.params);
        } catch (const std::exception& e) {
            what += std::string(" refused: ") + e.what();
        }
        const double t = sim->time();
        report([&](Reports& r) {
            r.params[c.lane] = sim->controller(c.lane).params();
            r.edits.emplace_back(t, std::move(what));
        });
    }

    void apply(ConfigCmd& c)
    {
        if (!sim) return;
        std::string what = std::move(c.what);
        try {
            sim->setConfig(c.config);  // keeps t continuous when Ts changes
        } catch (const std::exception& e) {
            what += std::string(" refused: ") + e.what();
        }
        const double t = sim->time();
        report([&](Reports& r) { r.edits.emplace_back(t, std::move(what)); });
    }

    void halt(std::string message)
    {
        running = false;
        stepRequested = false;
        pacer.resetMeter();
        report([&](Reports& r) { r.stops.push_back(std::move(message)); });
        reportStatus();
    }

    void reportStatus()
    {
        BridgeStatus s;
        s.running = running;
        s.simTime = lastT;
        s.realTimeFactor = pacer.realTimeFactor();
        s.rate = pacer.rate();
        s.dropped = dropped;
        s.produced = produced;
        report([&](Reports& r) { r.status = s; });
    }

    template <typename F>
    void report(F&& fill)
    {
        std::lock_guard lock(reportMutex);
        if (reports.epoch != epoch) {
            // Whatever is still waiting belongs to a run the GUI has replaced.
            reports.status.reset();
            reports.edits.clear();
            reports.stops.clear();
            reports.epoch = epoch;
        }
        fill(reports);
    }

    // Shared between the threads. mutex/cv guard pending and quit; the ring is lock-free.
    std::mutex mutex;
    std::condition_variable cv;
    std::vector<Command> pending;
    bool quit = false;
    std::atomic<bool> hasPending{false};  // lets the worker skip the mutex when nothing arrived
    boost::lockfree::spsc_queue<Slot> ring;
    std::mutex reportMutex;
    Reports reports;

    // The worker's own copies; only the worker thread touches these.
    std::vector<Command> inbox;
    std::size_t next = 0;  // first command of inbox not yet applied
    std::optional<core::Simulator> sim;
    RealtimePacer pacer;
    bool running = false;
    bool stepRequested = false;
    std::optional<double> duration;
    std::uint64_t epoch = 0;
    std::uint64_t produced = 0;
    std::uint64_t dropped = 0;
    double lastT = 0.0;
    Slot slot;

    std::thread thread;  // last: started once everything above exists
};

SimulationBridge::SimulationBridge(QObject* parent, std::size_t capacity) : QObject(parent)
{
    qRegisterMetaType<hsmc::core::ControllerParams>("hsmc::core::ControllerParams");
    qRegisterMetaType<hsmc::ui::BridgeStatus>("hsmc::ui::BridgeStatus");
    worker_ = std::make_unique<Worker>(capacity < 1 ? 1 : capacity);
    reportTimer_ = new QTimer(this);
    reportTimer_->setInterval(kReportPollMs);
    connect(reportTimer_, &QTimer::timeout, this, &SimulationBridge::takeReports);
    reportTimer_->start();
}

SimulationBridge::~SimulationBridge() = default;  // ~Worker stops and joins the thread

bool SimulationBridge::load(const core::Scenario& s, QString* error)
{
    if (auto why = core::validate(s)) {
        if (error) *error = QString::fromStdString(*why);
        return false;
    }
    scenario_ = s;
    loaded_ = true;
    ++epoch_;
    const double rate = status_.rate;
    status_ = BridgeStatus{};
    status_.rate = rate;
    worker_->send(LoadCmd{s, epoch_});
    emit cleared();
    return true;
}

void SimulationBridge::run()
{
    worker_->send(RunCmd{});
}
void SimulationBridge::pause()
{
    worker_->send(PauseCmd{});
}
void SimulationBridge::stepOnce()
{
    worker_->send(StepCmd{});
}

void SimulationBridge::reset()
{
    ++epoch_;
    status_.simTime = 0.0;
    status_.produced = status_.dropped = 0;
    worker_->send(ResetCmd{epoch_});
    emit cleared();
}

void SimulationBridge::setRate(double rate)
{
    if (!std::isfinite(rate)) return;
    worker_->send(RateCmd{rate});
}

void SimulationBridge::setDuration(std::optional<double> seconds)
{
    if (seconds && !(std::isfinite(*seconds) && *seconds > 0.0)) seconds.reset();
    if (seconds) scenario_.duration = *seconds;
    worker_->send(DurationCmd{seconds});
}

bool SimulationBridge::editLanes(Target target, QString* error, const std::string& what,
                                 const std::function<std::optional<std::string>(core::ControllerParams&)>& edit)
{
    if (!loaded_) {
        if (error) *error = QStringLiteral("no scenario is loaded");
        return false;
    }
    core::ControllerParams* lanes[2] = {&scenario_.lanes[0].params, &scenario_.lanes[1].params};
    core::ControllerParams next[2] = {*lanes[0], *lanes[1]};
    const bool on[2] = {target != Target::Hrfsmc, target != Target::Hrsmc};
    // All or nothing: both lanes are checked before either is sent.
    for (int lane = 0; lane < 2; ++lane) {
        if (!on[lane]) continue;
        if (auto why = edit(next[lane])) {
            if (error) *error = QString::fromStdString(laneName(lane) + ": " + *why);
            return false;
        }
    }
    for (int lane = 0; lane < 2; ++lane) {
        if (!on[lane]) continue;
        *lanes[lane] = next[lane];
        worker_->send(ParamsCmd{lane, next[lane], laneName(lane) + " " + what});
    }
    return true;
}

bool SimulationBridge::setParameter(Target target, const std::string& name, double value, QString* error)
{
    return editLanes(target, error, name + " = " + core::num(value),
                     [&](core::ControllerParams& p) { return core::setParameter(p, name, value); });
}

bool SimulationBridge::setFuzzy(Target target, const core::FuzzyParams& fuzzy, QString* error)
{
    return editLanes(target, error, "fuzzy gain", [&](core::ControllerParams& p) {
        p.fuzzy = fuzzy;
        return core::validate(p);
    });
}

void SimulationBridge::setMismatch(Target target, core::MismatchTerm term)
{
    editLanes(target, nullptr, "mismatch term " + std::string(core::toString(term)), [&](core::ControllerParams& p) {
        p.mismatch = term;
        return core::validate(p);
    });
}

bool SimulationBridge::setSimulation(const core::SimulationConfig& config, QString* error)
{
    if (!loaded_) {
        if (error) *error = QStringLiteral("no scenario is loaded");
        return false;
    }
    if (auto why = core::validate(config)) {
        if (error) *error = QString::fromStdString(*why);
        return false;
    }
    scenario_.sim = config;
    worker_->send(ConfigCmd{config, "simulation settings (Ts = " + core::num(config.ts) + " s)"});
    return true;
}

std::size_t SimulationBridge::drainInto(void (*fn)(void*, const SamplePair&), void* ctx)
{
    std::size_t delivered = 0;
    std::size_t popped = 0;
    const std::uint64_t current = epoch_;
    popped = worker_->ring.consume_all([&](const Slot& s) {
        if (s.epoch != current) return;  // a run replaced by load()/reset()
        fn(ctx, s.pair);
        ++delivered;
    });
    if (popped > 0) {
        // The worker may be waiting for room (as fast as possible); taking the mutex orders this
        // wake-up after its check of the ring, so it cannot be lost.
        {
            std::lock_guard lock(worker_->mutex);
        }
        worker_->cv.notify_one();
    }
    return delivered;
}

void SimulationBridge::takeReports()
{
    Reports r;
    {
        std::lock_guard lock(worker_->reportMutex);
        Reports& box = worker_->reports;
        if (!box.status && !box.params[0] && !box.params[1] && box.edits.empty() && box.stops.empty()) return;
        r = std::move(box);
        box = Reports{};
        box.epoch = r.epoch;
    }
    // Parameters are the simulator's current ones whatever the run: always take them.
    for (int lane = 0; lane < 2; ++lane) {
        if (!r.params[lane]) continue;
        applied_[lane] = *r.params[lane];
        emit paramsApplied(lane, applied_[lane]);
    }
    if (r.epoch != epoch_) return;  // status, edits and stops of a replaced run
    for (const auto& [t, what] : r.edits) emit editApplied(t, QString::fromStdString(what));
    if (r.status) {
        status_ = *r.status;
        emit statusChanged(status_);
    }
    for (const auto& message : r.stops) emit stopped(QString::fromStdString(message));
}

}  // namespace hsmc::ui
