// SPDX-License-Identifier: MIT
#include "sim/Scenario.h"

#include "control/ControllerKind.h"
#include "model/Format.h"
#include "sim/BaselineGains.h"
#include "sim/PaperCases.h"

#include <cmath>
#include <stdexcept>

namespace hsmc::core {

ControllerParams paperParams(const Plant& plant, double k1)
{
    const PaperCase& pc = paperCase(plant.id());
    ControllerParams p;
    p.n = plant.subsystems();
    p.c = pc.c;
    p.lambda = pc.lambda;
    p.k = pc.k;
    p.eta = pc.eta;
    p.dbar = pc.dbar;
    p.fuzzy.k1 = k1;
    // The baselines' gains: the lab's own defaults for the plant (sim/BaselineGains.h), or the
    // structs' generic ones for a plant that has none yet.
    if (const BaselineGains* g = baselineGains(plant.id())) {
        p.lqr = g->lqr;
        p.smc.k = g->smcK;
        p.smc.phi = g->smcPhi;
        p.twisting = g->twisting;
    }
    // SMC's surface weights a_i = alpha_i / alpha_1 = 1 / (λ1⋯λ_{i−1}) of the case's lambdas: the
    // aggregated surface is the hierarchy's top surface scaled by 1/alpha_1, so the two laws
    // differ in the law alone (one boundary-layer term instead of the reaching, switching and
    // mismatch terms). Derived here, so they follow the case. Entries past n are 0, as in every
    // SubVec.
    p.smc.a = SubVec{};
    p.smc.a[0] = 1.0;
    double product = 1.0;
    for (int i = 1; i < p.n; ++i) {
        product *= p.lambda[static_cast<std::size_t>(i - 1)];
        p.smc.a[static_cast<std::size_t>(i)] = 1.0 / product;
    }
    return p;
}

Scenario Scenario::paper(std::string_view plantId, double k1)
{
    const auto plant = makePlant(plantId);
    const PaperCase& pc = paperCase(plantId);
    Scenario s;
    s.plant = std::string(plantId);
    s.x0 = pc.x0;
    s.duration = pc.duration;
    for (Lane& lane : s.lanes) lane.params = paperParams(*plant, k1);
    return s;
}

std::vector<ParameterChange> differencesFromPaper(const Scenario& s)
{
    const auto plant = makePlant(s.plant);
    const ControllerParams paper = paperParams(*plant);
    std::vector<ParameterChange> out;
    for (std::size_t l = 0; l < s.lanes.size(); ++l) {
        const Lane& lane = s.lanes[l];
        for (const std::string& name : parameterNames(plant->subsystems())) {
            if (!controllerReads(lane.controller, name)) continue;
            const auto value = getParameter(lane.params, name);
            const auto reference = getParameter(paper, name);
            if (value && reference && *value != *reference)
                out.push_back({l, lane.controller, name, *value, *reference});
        }
    }
    return out;
}

std::optional<std::string> validate(const Scenario& s)
{
    std::shared_ptr<const Plant> plant;
    try {
        plant = makePlant(s.plant, s.plantParams);
    } catch (const std::invalid_argument& e) {
        return std::string(e.what());
    }
    if (auto why = validate(s.truePlant, *plant)) return why;
    try {
        (void)makeTruePlant(plant, s.truePlant);
    } catch (const std::invalid_argument& e) {
        return std::string(e.what());
    }
    if (!std::isfinite(s.duration) || s.duration <= 0.0) return std::string("duration must be a finite number > 0 s");
    for (int j = 0; j < kMaxStates; ++j) {
        if (!std::isfinite(s.x0[j])) return "x0 entry " + std::to_string(j + 1) + " must be finite";
        if (j >= plant->states() && s.x0[j] != 0.0)
            return std::string(plant->displayName()) + " has " + std::to_string(plant->states()) + " states";
    }
    if (s.lanes.empty() || s.lanes.size() > kMaxLanes)
        return "a scenario runs 1 to " + num(static_cast<int>(kMaxLanes)) + " controllers side by side";
    for (std::size_t i = 0; i < s.lanes.size(); ++i) {
        const Lane& lane = s.lanes[i];
        const ControllerKind* kind = findControllerKind(lane.controller);
        if (!kind)
            return "lane " + num(static_cast<int>(i + 1)) + ": unknown controller '" + lane.controller +
                   "' (known: " + controllerIdList() + ")";
        const std::string who = std::string(kind->displayName) + ": ";
        if (lane.params.n != plant->subsystems())
            return who + "parameters are for " + std::to_string(lane.params.n) + " subsystems, the " +
                   std::string(plant->displayName()) + " has " + std::to_string(plant->subsystems());
        if (auto why = validate(lane.params)) return who + *why;
        // What only the controller can judge (LQR: whether a stabilising gain exists for these
        // weights on this plant) is refused here too, before anything runs.
        try {
            (void)makeController(lane.controller, lane.params, *plant);
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            return what.starts_with(who) ? what : who + what;
        }
    }
    if (auto why = validate(s.sim)) return why;
    // A run shorter than one sample period has one row at t = 0 and says nothing.
    if (s.duration < s.sim.ts)
        return "duration (" + num(s.duration) + " s) is shorter than one sample period Ts (" + num(s.sim.ts) +
               " s): nothing would be simulated";
    return std::nullopt;
}

std::optional<std::size_t> findLane(const Scenario& s, std::string_view controllerId)
{
    for (std::size_t i = 0; i < s.lanes.size(); ++i)
        if (s.lanes[i].controller == controllerId) return i;
    return std::nullopt;
}

namespace {
// s has been validated by the caller (before its controllers were built, so a bad value is
// reported with the field's name rather than by a controller's constructor).
Simulator build(const Scenario& s, std::span<const Lane> lanes)
{
    // The model the controllers are designed on (LQR linearises it), not the true plant.
    auto plant = makePlant(s.plant, s.plantParams);
    std::vector<std::unique_ptr<SlidingModeController>> controllers;
    for (const Lane& lane : lanes) controllers.push_back(makeController(lane.controller, lane.params, *plant));
    return Simulator(std::move(plant), std::move(controllers), s.sim, s.x0, s.truePlant);
}
}  // namespace

Simulator makeSimulator(const Scenario& s)
{
    if (auto why = validate(s)) throw std::invalid_argument(*why);
    return build(s, s.lanes);
}

Simulator makeSingle(const Scenario& s, std::size_t lane)
{
    if (auto why = validate(s)) throw std::invalid_argument(*why);
    if (lane >= s.lanes.size())
        throw std::invalid_argument("the scenario has no lane " + num(static_cast<int>(lane + 1)));
    return build(s, std::span<const Lane>(&s.lanes[lane], 1));
}

}  // namespace hsmc::core
