#include "sim/Scenario.h"

#include <cmath>
#include <stdexcept>

namespace hsmc::core {

ControllerParams paperParams(const Plant& plant, double k1)
{
    const PaperCase pc = plant.paperCase();
    ControllerParams p;
    p.n = plant.subsystems();
    p.c = pc.c;
    p.lambda = pc.lambda;
    p.k = pc.k;
    p.eta = pc.eta;
    p.dbar = pc.dbar;
    p.fuzzy.k1 = k1;
    return p;
}

Scenario Scenario::paper(std::string_view plantId, double k1)
{
    const auto plant = makePlant(plantId);
    Scenario s;
    s.plant = std::string(plantId);
    s.x0 = plant->paperCase().x0;
    s.duration = plant->paperCase().duration;
    s.hrsmc = paperParams(*plant, k1);
    s.hrfsmc = s.hrsmc;
    return s;
}

std::optional<std::string> validate(const Scenario& s)
{
    std::shared_ptr<const Plant> plant;
    try {
        plant = makePlant(s.plant, s.plantParams);
    } catch (const std::invalid_argument& e) {
        return std::string(e.what());
    }
    if (!std::isfinite(s.duration) || s.duration <= 0.0) return std::string("duration must be a finite number > 0 s");
    for (int j = 0; j < kMaxStates; ++j) {
        if (!std::isfinite(s.x0[j])) return "x0 entry " + std::to_string(j + 1) + " must be finite";
        if (j >= plant->states() && s.x0[j] != 0.0)
            return std::string(plant->displayName()) + " has " + std::to_string(plant->states()) + " states";
    }
    for (const auto* p : {&s.hrsmc, &s.hrfsmc}) {
        const char* who = p == &s.hrsmc ? "HRSMC: " : "HRFSMC: ";
        if (p->n != plant->subsystems())
            return who + std::string("parameters are for ") + std::to_string(p->n) + " subsystems, the " +
                   std::string(plant->displayName()) + " has " + std::to_string(plant->subsystems());
        if (auto why = validate(*p)) return who + *why;
    }
    if (auto why = validate(s.sim)) return why;
    return std::nullopt;
}

namespace {
// s has been validated by the caller (before its controllers were built, so a bad value is
// reported with the field's name rather than by a controller's constructor).
Simulator build(const Scenario& s, std::vector<std::unique_ptr<SlidingModeController>> lanes)
{
    return Simulator(makePlant(s.plant, s.plantParams), std::move(lanes), s.sim, s.x0);
}
}  // namespace

Simulator makeSideBySide(const Scenario& s)
{
    if (auto why = validate(s)) throw std::invalid_argument(*why);
    std::vector<std::unique_ptr<SlidingModeController>> lanes;
    lanes.push_back(std::make_unique<Hrsmc>(s.hrsmc));
    lanes.push_back(std::make_unique<Hrfsmc>(s.hrfsmc));
    return build(s, std::move(lanes));
}

Simulator makeSingle(const Scenario& s, std::string_view controllerId)
{
    if (auto why = validate(s)) throw std::invalid_argument(*why);
    std::vector<std::unique_ptr<SlidingModeController>> lanes;
    lanes.push_back(makeController(controllerId, controllerId == "hrsmc" ? s.hrsmc : s.hrfsmc));
    return build(s, std::move(lanes));
}

}  // namespace hsmc::core
