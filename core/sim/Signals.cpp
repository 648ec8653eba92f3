// SPDX-License-Identifier: MIT
#include "sim/Signals.h"

#include "model/Format.h"

namespace hsmc::core {

std::vector<SignalInfo> signalCatalog(const Plant& plant, bool truePlant)
{
    const int n = plant.subsystems();
    const std::string uUnit(plant.inputUnit());
    std::vector<SignalInfo> c;
    c.reserve(static_cast<std::size_t>(4 * n + 8));
    for (int j = 0; j < 2 * n; ++j)
        c.push_back({"x" + num(j + 1), plant.stateName(j), plant.stateUnit(j), "state", SignalKind::StateEntry, j});
    c.push_back({"u", "u (control input)", uUnit, "input", SignalKind::Input, 0});
    // A surface s_i = c_i x_{2i−1} + x_{2i} has the unit of the rate x_{2i}.
    for (int i = 0; i < n; ++i)
        c.push_back({"s" + num(i + 1), "s" + num(i + 1) + " (subsystem surface)", plant.stateUnit(2 * i + 1), "surface",
                     SignalKind::Surface, i});
    // S_n mixes the subsystems' rates through the alpha_i: its unit is the first rate's only when
    // all agree, so it is labelled without one where they differ.
    bool sameUnit = true;
    for (int i = 1; i < n; ++i) sameUnit = sameUnit && plant.stateUnit(2 * i + 1) == plant.stateUnit(1);
    const std::string layerUnit = sameUnit ? plant.stateUnit(1) : std::string();
    c.push_back({"Sn", "S" + num(n) + " (top sliding surface)", layerUnit, "surface", SignalKind::TopSurface, 0});
    for (int i = 0; i + 1 < n; ++i)
        c.push_back({"S" + num(i + 1), "S" + num(i + 1) + " (layer)", i == 0 ? plant.stateUnit(1) : layerUnit,
                     "surface", SignalKind::Layer, i});
    c.push_back({"eta", "eta (switching gain)", "", "gain", SignalKind::Eta, 0});
    c.push_back({"u_eq", "u_eq (equivalent part of u)", uUnit, "input", SignalKind::UEquivalent, 0});
    c.push_back({"u_reach", "u_reach (reaching part of u)", uUnit, "input", SignalKind::UReaching, 0});
    c.push_back({"u_switch", "u_switch (switching part of u)", uUnit, "input", SignalKind::USwitching, 0});
    c.push_back({"u_mismatch", "u_mismatch (mismatch part of u)", uUnit, "input", SignalKind::UMismatch, 0});
    for (int i = 0; i < n; ++i) {
        const std::string rate = plant.stateUnit(2 * i + 1);
        const std::string accel = rate == "rad/s" ? "rad/s²" : rate == "m/s" ? "m/s²" : rate + "/s";
        c.push_back({"d" + num(i + 1), "d" + num(i + 1) + " (mismatch on x" + num(2 * i + 2) + "')", accel,
                     "disturbance", SignalKind::Disturbance, i});
    }
    if (truePlant) {
        c.push_back({"u_applied", "u_applied (input the plant received)", uUnit, "input", SignalKind::AppliedInput, 0});
        for (int j = 0; j < 2 * n; ++j)
            c.push_back({"y" + num(j + 1), "y" + num(j + 1) + " (x" + num(j + 1) + " as the controller saw it)",
                         plant.stateUnit(j), "measured", SignalKind::SeenState, j});
        // S_n's rate of change: S_n's unit per second (none when S_n has none).
        const std::string mismatchUnit = layerUnit.empty() ? std::string() : layerUnit == "rad/s" ? "rad/s²" : "m/s²";
        c.push_back({"d_eff", "d_eff (mismatch the model misses, Σ αᵢ(ẋ₂ᵢ − fᵢ − bᵢu))", mismatchUnit, "disturbance",
                     SignalKind::EffectiveMismatch, 0});
        c.push_back(
            {"D", "D (the law's bound on it, Σ |αᵢ| d̄ᵢ)", mismatchUnit, "disturbance", SignalKind::LumpedBound, 0});
    }
    return c;
}

std::vector<SignalInfo> plotSignals(const Plant& plant, bool truePlant)
{
    std::vector<SignalInfo> c = signalCatalog(plant, true);
    if (!truePlant) std::erase_if(c, [](const SignalInfo& s) { return s.kind == SignalKind::SeenState; });
    return c;
}

double signalValue(const Sample& s, SignalKind kind, int index)
{
    const ControlOutput& c = s.control;
    switch (kind) {
        case SignalKind::StateEntry:
            return s.x[static_cast<std::size_t>(index)];
        case SignalKind::Input:
            return c.u;
        case SignalKind::Surface:
            return c.surfaces.s[static_cast<std::size_t>(index)];
        case SignalKind::TopSurface:
            return c.surfaces.Sn;
        case SignalKind::Layer:
            return c.surfaces.layers[static_cast<std::size_t>(index)];
        case SignalKind::Eta:
            return c.eta;
        case SignalKind::UEquivalent:
            return c.uEquivalent;
        case SignalKind::UReaching:
            return c.uReaching;
        case SignalKind::USwitching:
            return c.uSwitching;
        case SignalKind::UMismatch:
            return c.uMismatch;
        case SignalKind::Disturbance:
            return s.d[static_cast<std::size_t>(index)];
        case SignalKind::AppliedInput:
            return s.uApplied;
        case SignalKind::SeenState:
            return s.seen[static_cast<std::size_t>(index)];
        case SignalKind::EffectiveMismatch:
            return s.effectiveMismatch;
        case SignalKind::LumpedBound:
            return c.lumpedBound;
    }
    return 0.0;
}

int findSignal(const std::vector<SignalInfo>& catalog, std::string_view id)
{
    for (std::size_t i = 0; i < catalog.size(); ++i)
        if (catalog[i].id == id) return static_cast<int>(i);
    return -1;
}

}  // namespace hsmc::core
