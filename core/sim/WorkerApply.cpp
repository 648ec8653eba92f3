// SPDX-License-Identifier: MIT
// What each command of the owner does on the simulation thread (sim/WorkerCommand.h), the replay
// of "continue from here", and how applied edits become events and reports.
#include "sim/WorkerImpl.h"

#include "control/ControllerKind.h"
#include "model/Format.h"
#include "sim/EventEdits.h"
#include "sim/KickPulse.h"

#include <exception>

namespace hsmc::core {

namespace {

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

void SimulationWorker::Impl::apply(ReplayCmd& c)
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
void SimulationWorker::Impl::endReplay()
{
    if (!replaying) return;
    replaying = false;
    const double t = lastT;
    report([&](WorkerReports& r) { r.replayedTo = t; });
}

// Before each sample of a replay: the end, or the events stamped with this sample. Returns
// false when the replay has ended (or an event was refused) and the loop must look again.
bool SimulationWorker::Impl::replayStep()
{
    if (sim->time() > replayUntil + 0.5 * sim->config().ts) {
        replaying = false;
        backlog = true;  // the replay filled the ring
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

void SimulationWorker::Impl::apply(LoadCmd& c)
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
        for (const Lane& lane : c.scenario.lanes) laneNames.emplace_back(controllerKind(lane.controller).displayName);
    } catch (const std::exception& e) {
        // The owner validated the scenario, so this is a core inconsistency; say so, run nothing.
        sim.reset();
        report([&](WorkerReports& r) { r.stops.emplace_back(std::string("Cannot load the scenario: ") + e.what()); });
    }
    if (sim) {
        report([&](WorkerReports& r) {
            for (std::size_t lane = 0; lane < sim->lanes(); ++lane) r.params[lane] = sim->controller(lane).params();
        });
    }
    reportStatus();
}

void SimulationWorker::Impl::apply(RunCmd&)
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

void SimulationWorker::Impl::apply(PauseCmd&)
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

void SimulationWorker::Impl::apply(StepCmd&)
{
    if (!sim || replaying) return;
    running = false;
    stepRequested = true;
    pacer.resetMeter();
}

void SimulationWorker::Impl::apply(ResetCmd& c)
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

void SimulationWorker::Impl::apply(RateCmd& c)
{
    if (pacer.asFastAsPossible()) backlog = true;  // the ring may be full: let the owner take it first
    pacer.setRate(c.rate);
    reportStatus();
}

void SimulationWorker::Impl::apply(ParamsCmd& c)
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

void SimulationWorker::Impl::apply(ConfigCmd& c)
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

void SimulationWorker::Impl::apply(TruthCmd& c)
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

void SimulationWorker::Impl::apply(KickCmd& c)
{
    if (!sim) return;
    AppliedEdit a{sim->time(), Event{sim->sampleIndex(), EventKind::Kick, 0, {}, c.joint, c.size, c.duration}, {}};
    // Checked first: a refused kick is reported and the run goes on (a replay refusing it stops).
    if (auto why = sim->checkKick(a.event)) return refuse(*why);
    if (sim->apply(a.event)) edits.push_back({a.t, a.event, describeKick(a.event, sim->plant())});
}

// An applied change becomes an event stamped with the sample it takes effect before.
void SimulationWorker::Impl::record(std::uint32_t lanes, std::vector<Assignment> changes)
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

void SimulationWorker::Impl::refuse(std::string why)
{
    const double t = sim->time();
    report([&](WorkerReports& r) { r.refused.emplace_back(t, std::move(why)); });
}

// The edits of this step boundary go to the owner together, merged where they can be.
void SimulationWorker::Impl::flushEdits()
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

void SimulationWorker::Impl::halt(std::string message)
{
    endReplay();
    running = false;
    stepRequested = false;
    pacer.resetMeter();
    report([&](WorkerReports& r) { r.stops.push_back(std::move(message)); });
    reportStatus();
}

}  // namespace hsmc::core
