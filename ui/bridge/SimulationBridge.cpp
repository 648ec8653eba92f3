// SPDX-License-Identifier: MIT
#include "SimulationBridge.h"

#include "control/ControllerKind.h"
#include "sim/EventEdits.h"
#include "sim/KickPulse.h"

#include <QMetaType>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {

constexpr int kReportPollMs = 20;  // about one frame

}  // namespace

SimulationBridge::SimulationBridge(QObject* parent, std::size_t capacity) : QObject(parent)
{
    qRegisterMetaType<hsmc::core::ControllerParams>("hsmc::core::ControllerParams");
    qRegisterMetaType<hsmc::ui::BridgeStatus>("hsmc::ui::BridgeStatus");
    qRegisterMetaType<hsmc::core::Event>("hsmc::core::Event");
    worker_ = std::make_unique<core::SimulationWorker>(capacity < 1 ? 1 : capacity);
    reportTimer_ = new QTimer(this);
    reportTimer_->setInterval(kReportPollMs);
    connect(reportTimer_, &QTimer::timeout, this, &SimulationBridge::takeReports);
    reportTimer_->start();
}

SimulationBridge::~SimulationBridge() = default;  // ~SimulationWorker stops and joins the thread

bool SimulationBridge::load(const core::Scenario& s, QString* error)
{
    if (auto why = worker_->load(s)) {
        if (error) *error = QString::fromStdString(*why);
        return false;
    }
    scenario_ = s;
    loaded_ = true;
    replaying_ = false;
    const double rate = status_.rate;
    status_ = BridgeStatus{};
    status_.rate = rate;
    emit cleared();
    return true;
}

bool SimulationBridge::replay(const core::Scenario& start, const core::EventLog& events, double until, bool resume,
                              QString* error)
{
    if (auto why = worker_->replay(start, events, until, resume)) {
        if (error) *error = QString::fromStdString(*why);
        return false;
    }
    scenario_ = start;
    loaded_ = true;
    const double rate = status_.rate;
    status_ = BridgeStatus{};
    status_.rate = rate;
    replaying_ = true;
    emit cleared();
    return true;
}

void SimulationBridge::run()
{
    worker_->run();
}

void SimulationBridge::pause()
{
    worker_->pause();
}

void SimulationBridge::stepOnce()
{
    worker_->stepOnce();
}

void SimulationBridge::reset()
{
    status_.simTime = 0.0;
    status_.produced = status_.dropped = 0;
    replaying_ = false;
    worker_->reset();
    emit cleared();
}

void SimulationBridge::setRate(double rate)
{
    worker_->setRate(rate);
}

void SimulationBridge::setDuration(std::optional<double> seconds)
{
    if (seconds && !(std::isfinite(*seconds) && *seconds > 0.0)) seconds.reset();
    if (seconds) scenario_.duration = *seconds;
    worker_->setDuration(seconds);
}

bool SimulationBridge::editLanes(Target target, QString* error,
                                 const std::function<std::optional<std::string>(core::ControllerParams&)>& edit)
{
    if (!loaded_) {
        if (error) *error = QStringLiteral("no scenario is loaded");
        return false;
    }
    const std::size_t lanes = std::min<std::size_t>(scenario_.lanes.size(), 2);
    const bool on[2] = {target != Target::Hrfsmc, target != Target::Hrsmc && lanes > 1};
    core::ControllerParams next[2];
    // All or nothing: both lanes are checked before either is sent.
    for (std::size_t lane = 0; lane < lanes; ++lane) {
        next[lane] = scenario_.lanes[lane].params;
        if (!on[lane]) continue;
        if (auto why = edit(next[lane])) {
            const auto name = core::controllerKind(scenario_.lanes[lane].controller).displayName;
            if (error) *error = QString::fromStdString(std::string(name) + ": " + *why);
            return false;
        }
    }
    core::SimulationWorker::LaneParams send;
    for (std::size_t lane = 0; lane < lanes; ++lane) {
        if (!on[lane]) continue;
        scenario_.lanes[lane].params = next[lane];
        send[lane] = next[lane];
    }
    worker_->setParams(send);  // both lanes in one command: one event when they change alike
    return true;
}

bool SimulationBridge::setParameter(Target target, const std::string& name, double value, QString* error)
{
    return editLanes(target, error, [&](core::ControllerParams& p) { return core::setParameter(p, name, value); });
}

bool SimulationBridge::setFuzzy(Target target, const core::FuzzyParams& fuzzy, QString* error)
{
    return editLanes(target, error, [&](core::ControllerParams& p) {
        p.fuzzy = fuzzy;
        return core::validate(p);
    });
}

void SimulationBridge::setMismatch(Target target, core::MismatchTerm term)
{
    editLanes(target, nullptr, [&](core::ControllerParams& p) {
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
    worker_->setConfig(config);
    return true;
}

bool SimulationBridge::setTruePlant(const core::TruePlant& truth, QString* error)
{
    if (!loaded_) {
        if (error) *error = QStringLiteral("no scenario is loaded");
        return false;
    }
    try {
        // Validates, and checks the erred parameters still make a plant (a mass above zero, …).
        (void)core::makeTruePlant(core::makePlant(scenario_.plant, scenario_.plantParams), truth);
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    scenario_.truePlant = truth;
    worker_->setTruth(truth);
    return true;
}

bool SimulationBridge::kick(int joint, double size, double duration, QString* error)
{
    if (!loaded_) {
        if (error) *error = QStringLiteral("no scenario is loaded");
        return false;
    }
    core::Event e;
    e.kind = core::EventKind::Kick;
    e.joint = joint;
    e.size = size;
    e.duration = duration;
    if (auto why = core::checkKick(e, *core::makePlant(scenario_.plant, scenario_.plantParams), scenario_.sim.ts)) {
        // The sample is the simulation thread's to stamp; the message names the kick without it.
        if (error) *error = QString::fromStdString(*why).replace(QStringLiteral("event @0 kick: "), QString());
        return false;
    }
    worker_->kick(joint, size, duration);
    return true;
}

void SimulationBridge::takeReports()
{
    core::WorkerReports r = worker_->takeReports();
    if (r.empty()) return;
    for (int lane = 0; lane < 2; ++lane) {
        if (!r.params[lane]) continue;
        applied_[lane] = *r.params[lane];
        emit paramsApplied(lane, applied_[lane]);
    }
    for (const auto& [t, why] : r.refused) emit editApplied(t, QString::fromStdString(why));
    for (const core::AppliedEdit& e : r.edits) {
        if (replaying_ && e.event.kind == core::EventKind::Edit) {
            // The replayed values become what the GUI holds, as if it had sent them again. They
            // were applied once already, so applyEdit accepts them.
            std::vector<core::ControllerParams> lanes;
            for (const core::Lane& lane : scenario_.lanes) lanes.push_back(lane.params);
            if (!core::applyEdit(e.event, lanes, scenario_.sim, scenario_.truePlant))
                for (std::size_t i = 0; i < lanes.size(); ++i) scenario_.lanes[i].params = std::move(lanes[i]);
        }
        emit eventApplied(e.t, e.event);
        emit editApplied(e.t, QString::fromStdString(e.text));
    }
    if (r.status) {
        status_ = *r.status;
        emit statusChanged(status_);
    }
    if (r.replayedTo && replaying_) {
        replaying_ = false;
        emit replayed(*r.replayedTo);
    }
    for (const auto& message : r.stops) emit stopped(QString::fromStdString(message));
}

}  // namespace hsmc::ui
