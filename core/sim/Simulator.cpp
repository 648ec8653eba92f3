// SPDX-License-Identifier: MIT
#include "sim/Simulator.h"

#include "model/Format.h"
#include "sim/ControlledStep.h"
#include "sim/EventEdits.h"
#include "sim/StopText.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsmc::core {

using detail::stepControlled;
namespace odeint = boost::numeric::odeint;

using detail::timeText;

std::optional<std::string> validate(const SimulationConfig& c)
{
    if (!std::isfinite(c.ts) || c.ts <= 0.0) return std::string("the sample period Ts must be a finite number > 0 s");
    if (c.ts > 1.0) return std::string("the sample period Ts must be at most 1 s");
    if (c.substeps < 1 || c.substeps > 10000) return std::string("substeps must be between 1 and 10000");
    if (!std::isfinite(c.amplitude) || c.amplitude < 0.0) return std::string("the disturbance amplitude must be ≥ 0");
    if (!std::isfinite(c.absTol) || !std::isfinite(c.relTol) || !(c.absTol >= 1e-15) || !(c.relTol >= 1e-15) ||
        c.absTol > 1.0 || c.relTol > 1.0)
        return std::string("integrator tolerances must be between 1e-15 (what a double can resolve) and 1");
    if (!std::isfinite(c.divergenceLimit) || c.divergenceLimit <= 0.0)
        return std::string("the divergence limit must be > 0");
    if (!std::isfinite(c.angleLimit) || !(c.angleLimit > 0.0))
        return std::string("the angle limit (angle_limit) must be a finite number > 0 rad");
    if (!std::isfinite(c.trackLimit) || !(c.trackLimit > 0.0))
        return std::string("the track limit (track_limit) must be a finite number > 0 m");
    return std::nullopt;
}

Simulator::Simulator(std::shared_ptr<const Plant> plant, std::vector<std::unique_ptr<SlidingModeController>> lanes,
                     const SimulationConfig& config, const State& x0, const TruePlant& truth)
    : plant_(std::move(plant)), controllers_(std::move(lanes)), config_(config), x0_(x0), truth_(truth)
{
    if (!plant_) throw std::invalid_argument("no plant");
    truePlant_ = makeTruePlant(plant_, truth_);  // validates truth_
    real_ = !truth_.ideal();
    setQuanta();
    if (controllers_.empty()) throw std::invalid_argument("no controller");
    for (const auto& c : controllers_) {
        if (!c || c->params().n != plant_->subsystems())
            throw std::invalid_argument("a controller's subsystem count does not match the " +
                                        std::string(plant_->displayName()));
        if (c->memorySize() < 0 || c->memorySize() > kControllerMemory)
            throw std::invalid_argument(std::string(c->displayName()) + " needs more memory than a lane holds");
    }
    if (auto why = validate(config_)) throw std::invalid_argument(*why);
    states_ = plant_->states();
    envelope_ = plant_->envelope();
    if (envelope_.size() > limits_.size()) throw std::invalid_argument("the plant's envelope has too many limits");
    limitCount_ = static_cast<int>(envelope_.size());
    for (int i = 0; i < limitCount_; ++i) {
        Limit& l = limits_[i];
        for (int j = 0; j < states_; ++j) {
            if (envelope_[i].weights[j] == 0.0) continue;
            l.index[l.terms] = j;
            l.weight[l.terms] = envelope_[i].weights[j];
            ++l.terms;
        }
    }
    boundEnvelope();
    setInitialState(x0);
    scratch_.resize(controllers_.size());
    fb_.resize(controllers_.size());
    seen_.resize(controllers_.size());
    reset();
}

void Simulator::reset()
{
    state_ = SimulatorState{};
    LaneState start;
    start.x = x0_;
    state_.lanes.assign(controllers_.size(), start);
    state_.disturbance.reseed(config_.seed);
    // The true plant's memory even for an ideal plant: a live edit may make it real (setTruth).
    for (LaneState& ls : state_.lanes) resetTrueMemory(ls);
    state_.noise.reseed(noiseSeed(config_.seed));
    real_ = !truth_.ideal();
}

void Simulator::restore(const SimulatorState& s)
{
    if (s.lanes.size() != controllers_.size())
        throw std::invalid_argument("the state is of a simulator with another number of lanes");
    state_ = s;
}

void Simulator::setParams(std::size_t lane, const ControllerParams& p)
{
    if (lane >= controllers_.size()) throw std::invalid_argument("no such controller lane");
    if (p.n != plant_->subsystems()) throw std::invalid_argument("the parameters are for another plant");
    controllers_[lane]->setParams(p);
}

void Simulator::setConfig(const SimulationConfig& c)
{
    if (auto why = validate(c)) throw std::invalid_argument(*why);
    // Keep t_k continuous across a change of Ts: restart the count at the current time. (Only
    // then: re-anchoring changes the last bits of later t_k, and a replay must match exactly.)
    if (c.ts != config_.ts) {
        state_.t0 = time();
        state_.steps = 0;
    }
    config_ = c;
    boundEnvelope();
}

void Simulator::setInitialState(const State& x0)
{
    for (int j = 0; j < kMaxStates; ++j) {
        if (!std::isfinite(x0[j])) throw std::invalid_argument("x0 must be finite");
        if (j >= plant_->states() && x0[j] != 0.0) throw std::invalid_argument("x0 has entries past the plant's state");
    }
    x0_ = x0;
}

std::optional<std::string> Simulator::checkKick(const Event& e) const
{
    return core::checkKick(e, *plant_, config_.ts);
}

bool Simulator::apply(const Event& e)
{
    if (state_.status != RunStatus::Running) return false;
    if (e.kind == EventKind::Kick) {
        if (auto why = checkKick(e)) {
            stop(RunStatus::Refused, *why);
            return false;
        }
        // Stamped with the sample it acts from: an event applied live is the next sample's.
        Event now = e;
        now.sample = state_.sample;
        state_.kicks.push_back(startKick(now, config_.ts));
        return true;
    }
    std::vector<ControllerParams> params;
    params.reserve(controllers_.size());
    for (const auto& c : controllers_) params.push_back(c->params());
    SimulationConfig config = config_;
    TruePlant truth = truth_;
    if (auto why = applyEdit(e, params, config, truth)) {
        stop(RunStatus::Refused, *why);
        return false;
    }
    if (e.lanes == 0 && truth != truth_) {
        std::optional<std::string> why = validate(truth, *plant_);
        if (!why) {
            try {
                (void)makeTruePlant(plant_, truth);  // the erred parameters must make a plant
            } catch (const std::invalid_argument& x) {
                why = x.what();
            }
        }
        if (why) {
            stop(RunStatus::Refused, "event @" + std::to_string(e.sample) + ": " + *why);
            return false;
        }
    }
    // Everything was validated, so none of these throws: the event applies whole.
    if (e.lanes == 0) {
        setConfig(config);
        if (truth != truth_) setTruth(truth);
    } else {
        for (std::size_t lane = 0; lane < controllers_.size(); ++lane)
            if (lane < 32 && (e.lanes & (1u << lane))) setParams(lane, params[lane]);
    }
    return true;
}

void Simulator::stop(RunStatus status, std::string message)
{
    state_.status = status;
    state_.message = std::move(message);
}

void Simulator::integrate(State& x, double t, double u, const SubVec& d, const Dynamics& fbAtX,
                          const SubVec* kick) const
{
    const Plant& plant = *plant_;
    const double h = config_.ts / config_.substeps;
    if (kick) {
        // A kick's force is constant over the sample (it starts and stops at sample boundaries),
        // so the step stays smooth in t; M(x) changes with x, so every stage solves with its own.
        auto pushed = [&plant, u, &d, kick](const State& s, State& dsdt, double) {
            plant.derivative(s, u, d, dsdt);
            addGeneralisedForce(plant, *kick, s, dsdt);
        };
        if (config_.integrator == Integrator::Rk4) {
            odeint::runge_kutta4<State> rk4;
            for (int j = 0; j < config_.substeps; ++j) rk4.do_step(pushed, x, t + j * h, h);
        } else {
            stepControlled(pushed, x, t, h, config_);
        }
        return;
    }
    auto system = [&plant, u, &d](const State& s, State& dsdt, double) { plant.derivative(s, u, d, dsdt); };
    if (config_.integrator == Integrator::Rk4) {
        // odeint's classic RK4, stepped by hand: no observer and no step-size logic. The first
        // stage of the first substep is f(x) + b(x)·u + d, which the controller has just asked
        // the plant for, so do_step is given that derivative instead of evaluating it again.
        odeint::runge_kutta4<State> rk4;
        State dxdt{};
        for (int i = 0; i < plant.subsystems(); ++i) {
            dxdt[2 * i] = x[2 * i + 1];
            dxdt[2 * i + 1] = fbAtX.f[i] + fbAtX.b[i] * u + d[i];
        }
        rk4.do_step(system, x, dxdt, t, h);
        for (int j = 1; j < config_.substeps; ++j) rk4.do_step(system, x, t + j * h, h);
    } else {
        stepControlled(system, x, t, h, config_);
    }
}

void Simulator::boundEnvelope()
{
    for (int i = 0; i < limitCount_; ++i)
        limits_[i].bound = envelope_[i].kind == EnvelopeKind::Angle ? config_.angleLimit : config_.trackLimit;
}

// Inlined into step(): it runs for every lane at every sample.
inline int Simulator::firstOutside(const State& x) const
{
    for (int j = 0; j < states_; ++j)
        if (!(std::abs(x[j]) <= config_.divergenceLimit)) return j;  // NaN fails too
    for (int i = 0; i < limitCount_; ++i) {
        const Limit& l = limits_[i];
        double q = 0.0;
        for (int t = 0; t < l.terms; ++t) q += l.weight[t] * x[l.index[t]];
        if (std::abs(q) > l.bound) return kEnvelope + i;
    }
    return kInside;
}

void Simulator::stopOutside(std::size_t lane, double t, int check)
{
    const State& x = state_.lanes[lane].x;
    const std::string who = std::string(controllers_[lane]->displayName());
    if (check < kEnvelope) {
        stop(RunStatus::Diverged, detail::divergedText(who, t, check, x[check], config_.divergenceLimit));
        return;
    }
    stop(RunStatus::Fell,
         detail::fellText(who, t, envelope_[check - kEnvelope], x, states_, config_.angleLimit, config_.trackLimit));
}

bool Simulator::step(std::span<Sample> out)
{
    if (state_.status != RunStatus::Running) return false;
    if (out.size() < controllers_.size()) throw std::invalid_argument("step() needs one sample slot per lane");
    const double t = time();
    const int n = plant_->subsystems();

    for (std::size_t lane = 0; lane < controllers_.size(); ++lane) {
        if (const int check = firstOutside(state_.lanes[lane].x); check != kInside) {
            stopOutside(lane, t, check);
            return false;
        }
    }

    const SubVec d = state_.disturbance.next(n, config_.amplitude, config_.disturbance);
    if (real_) measure();
    SubVec kickQ{};
    const SubVec* kick = kickForce(state_.kicks, state_.sample, kickQ) ? &kickQ : nullptr;

    for (std::size_t lane = 0; lane < controllers_.size(); ++lane) {
        LaneState& ls = state_.lanes[lane];
        const State& y = real_ ? seen_[lane] : ls.x;
        fb_[lane] = plant_->dynamics(y);
        scratch_[lane] = controllers_[lane]->step(y, fb_[lane], ls.memory, config_.ts);
        const ControlOutput& c = scratch_[lane];
        if (c.singular || !std::isfinite(c.u)) {
            const std::string_view who = controllers_[lane]->displayName();
            stop(c.singular ? RunStatus::Singular : RunStatus::Diverged,
                 c.singular
                     ? detail::singularText(who, t, c.denominator, controllers_[lane]->params().singularThreshold)
                     : detail::nonFiniteText(who, t));
            return false;
        }
    }

    for (std::size_t lane = 0; lane < controllers_.size(); ++lane) {
        State& x = state_.lanes[lane].x;
        out[lane].t = t;
        out[lane].x = x;
        out[lane].control = scratch_[lane];
        out[lane].d = d;
        try {
            const SubVec& alpha = scratch_[lane].surfaces.alpha;
            if (!real_) {
                out[lane].seen = x;
                out[lane].uApplied = scratch_[lane].u;
                double missed = 0.0;  // the model is exact: it misses d (and a kick) alone
                for (int i = 0; i < n; ++i) missed += alpha[i] * d[i];
                if (kick) {
                    const SubVec a = plant_->forcedAcceleration(x, *kick);
                    for (int i = 0; i < n; ++i) missed += alpha[i] * a[i];
                }
                out[lane].effectiveMismatch = missed;
                state_.lanes[lane].uLag = scratch_[lane].u;  // the actuator's output, should a lag start
                integrate(x, t, scratch_[lane].u, d, fb_[lane], kick);
            } else {
                out[lane].seen = seen_[lane];
                double uAt0 = 0.0;
                const double v = actuate(state_.lanes[lane], scratch_[lane].u, uAt0);
                out[lane].uApplied = uAt0;
                out[lane].effectiveMismatch = missedByModel(x, scratch_[lane].u, uAt0, d, alpha, kick);
                integrateTrue(x, t, v, uAt0, d, kick);
            }
        } catch (const std::exception& e) {
            // odeint's controlled stepper gives up (throws) when it cannot meet its tolerance
            // with a step it can still take: that is a run that left the modelled region.
            // Sample k is valid; the run stops before the next one.
            stop(RunStatus::Diverged, std::string(controllers_[lane]->displayName()) +
                                          ": the integrator failed after t = " + timeText(t) + " s (" + e.what() + ")");
        }
    }
    ++state_.steps;
    ++state_.sample;
    return true;
}

}  // namespace hsmc::core
