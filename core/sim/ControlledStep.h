// SPDX-License-Identifier: MIT
#pragma once
// One control sample with odeint's controlled stepper: shared by Simulator.cpp (the model's step)
// and SimulatorTruePlant.cpp (the true plant's). Private to core/sim.
#include "model/Format.h"
#include "model/Types.h"
#include "sim/SimulationConfig.h"

// GCC 12 warns of maybe-uninitialised members inside odeint's Cash–Karp stepper copy; they are
// written before they are read (odeint's own resizer), so silence it for this header only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <stdexcept>

namespace hsmc::core::detail {

namespace odeint = boost::numeric::odeint;

// Step attempts the controlled stepper may make within one control sample (a few are normal).
inline constexpr int kMaxStepAttempts = 20000;

// One control sample [t, t + ts] with odeint's controlled Cash–Karp 5(4), starting from step h.
// Cash–Karp has no first-same-as-last memory, so u jumping between samples is harmless. try_step
// in our own loop rather than integrate_adaptive: a step size that collapses (a state the
// tolerance cannot follow) must end the run with a message, never spin.
template <class System>
void stepControlled(System& system, State& x, double t, double h, const SimulationConfig& config)
{
    // GCC 12 warns, when it inlines the copy of the fresh Cash–Karp stepper into the controlled
    // one, that the stepper's scratch arrays are copied uninitialised: they are scratch, written
    // before every read. A false positive of odeint's own code, silenced here only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
    auto stepper = odeint::make_controlled(config.absTol, config.relTol, odeint::runge_kutta_cash_karp54<State>());
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
    const double end = t + config.ts;
    double tt = t, dt = h;
    for (int attempts = 0; end - tt > 1e-12 * config.ts; ++attempts) {
        if (attempts == kMaxStepAttempts || !(dt > 0.0))
            throw std::runtime_error("no progress: the step size collapsed to " + num(dt) + " s within one sample");
        dt = std::min(dt, end - tt);
        (void)stepper.try_step(system, x, tt, dt);
    }
}

}  // namespace hsmc::core::detail
