// SPDX-License-Identifier: MIT
// Simulator's true plant (sim/TruePlant.h): how it differs from the model at each step — its own
// parameters, friction and kicks as generalised forces, the actuator (saturation, delay, lag),
// the measurement (delay, noise, encoders) and what the model misses of it. Simulator.cpp has the
// step itself.
#include "sim/Simulator.h"

#include "sim/ControlledStep.h"
#include "sim/KickPulse.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hsmc::core {

using detail::stepControlled;
namespace odeint = boost::numeric::odeint;

void Simulator::resetTrueMemory(LaneState& ls) const
{
    // Before t = 0 the plant rested at x0 and the actuator had received nothing.
    ls.measured.assign(static_cast<std::size_t>(truth_.measurementDelay), x0_);
    ls.commands.assign(static_cast<std::size_t>(truth_.actuationDelay), 0.0);
    ls.uLag = 0.0;
    for (int i = 0; i < plant_->subsystems(); ++i)
        ls.lastPositions[i] = quantum_[i] * std::round(x0_[2 * i] / quantum_[i]);
}

void Simulator::setQuanta()
{
    for (int i = 0; i < plant_->subsystems(); ++i)
        quantum_[i] = plant_->stateUnit(2 * i) == "m" ? 1.0 / truth_.countsPerMetre
                                                      : 2.0 * std::numbers::pi / truth_.countsPerRev;
}

void Simulator::setTruth(const TruePlant& t)
{
    auto plant = makeTruePlant(plant_, t);  // validates t; throws, changing nothing
    const bool requantise = t.measurement == Measurement::Quantised &&
                            (truth_.measurement != Measurement::Quantised || t.countsPerRev != truth_.countsPerRev ||
                             t.countsPerMetre != truth_.countsPerMetre);
    truth_ = t;
    truePlant_ = std::move(plant);
    setQuanta();
    // The delay lines keep the length they had at the reset: a lane with one is still real.
    bool lines = false;
    for (const LaneState& ls : state_.lanes) lines = lines || !ls.measured.empty() || !ls.commands.empty();
    real_ = !truth_.ideal() || lines;
    // Encoders switched on (or changed) now start from the position they read now: the first
    // rate they give is zero rather than the jump from the reset's position.
    if (requantise)
        for (LaneState& ls : state_.lanes)
            for (int i = 0; i < plant_->subsystems(); ++i)
                ls.lastPositions[i] = quantum_[i] * std::round(ls.x[2 * i] / quantum_[i]);
}

void Simulator::integrateTrue(State& x, double t, double v, double uAt0, const SubVec& d, const SubVec* kick) const
{
    const Plant& plant = *truePlant_;
    const double tau = truth_.lag;
    const Friction& friction = truth_.friction;
    const bool rubs = friction.on();
    // τ u_a' = v − u_a with v held: u_a(t + s) = v + (u_a(t) − v) e^{−s/τ}, exactly, so every
    // stage sees the lagged input at its own time (smooth in t: RK4 keeps its order).
    auto system = [&](const State& s, State& dsdt, double tt) {
        const double u = tau > 0.0 ? v + (uAt0 - v) * std::exp(-(tt - t) / tau) : v;
        plant.derivative(s, u, d, dsdt);
        if (rubs) addFriction(plant, friction, s, dsdt);
        if (kick) addGeneralisedForce(plant, *kick, s, dsdt);
    };
    const double h = config_.ts / config_.substeps;
    if (config_.integrator == Integrator::Rk4) {
        odeint::runge_kutta4<State> rk4;
        for (int j = 0; j < config_.substeps; ++j) rk4.do_step(system, x, t + j * h, h);
        return;
    }
    stepControlled(system, x, t, h, config_);
}

double Simulator::missedByModel(const State& x, double u, double uApplied, const SubVec& d, const SubVec& alpha,
                                const SubVec* kick) const
{
    // The true plant's accelerations at x with the input it receives, against the model's with u.
    State truth{};
    truePlant_->derivative(x, uApplied, d, truth);
    if (truth_.friction.on()) addFriction(*truePlant_, truth_.friction, x, truth);
    if (kick) addGeneralisedForce(*truePlant_, *kick, x, truth);
    const Dynamics model = plant_->dynamics(x);
    double missed = 0.0;
    for (int i = 0; i < plant_->subsystems(); ++i)
        missed += alpha[i] * (truth[2 * i + 1] - model.f[i] - model.b[i] * u);
    return missed;
}

void Simulator::measure()
{
    const int states = states_;
    const std::size_t k = static_cast<std::size_t>(state_.sample);
    if (truth_.measurement == Measurement::Noise)
        for (int j = 0; j < states; ++j) noise_[j] = state_.noise.next();  // once for every lane
    for (std::size_t lane = 0; lane < controllers_.size(); ++lane) {
        LaneState& ls = state_.lanes[lane];
        State y = ls.x;
        if (!ls.measured.empty()) {
            State& slot = ls.measured[k % ls.measured.size()];
            y = slot;  // x(t_{k−N})
            slot = ls.x;
        }
        if (truth_.measurement == Measurement::Noise) {
            for (int j = 0; j < states; ++j) y[j] += truth_.noiseSigma[j] * noise_[j];
        } else if (truth_.measurement == Measurement::Quantised) {
            for (int i = 0; i < plant_->subsystems(); ++i) {
                const double q = quantum_[i] * std::round(y[2 * i] / quantum_[i]);
                y[2 * i + 1] = (q - ls.lastPositions[i]) / config_.ts;
                y[2 * i] = q;
                ls.lastPositions[i] = q;
            }
        }
        seen_[lane] = y;
    }
}

double Simulator::actuate(LaneState& ls, double u, double& uAt0) const
{
    double v = truth_.uMax > 0.0 ? std::clamp(u, -truth_.uMax, truth_.uMax) : u;
    if (!ls.commands.empty()) {
        double& slot = ls.commands[static_cast<std::size_t>(state_.sample) % ls.commands.size()];
        std::swap(v, slot);  // v = u_{k−N}; the slot keeps u_k
    }
    if (truth_.lag > 0.0) {
        uAt0 = ls.uLag;
        ls.uLag = v + (uAt0 - v) * std::exp(-config_.ts / truth_.lag);
    } else {
        uAt0 = v;
        ls.uLag = v;  // held to t_{k+1}: a lag switched on then starts from it
    }
    return v;
}

}  // namespace hsmc::core
