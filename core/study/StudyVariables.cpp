// SPDX-License-Identifier: MIT
// What a study may vary on a plant (with units, the paper's value and a default range), the
// guide lines a map draws, and the singular layer weight of the law.
#include "control/HierarchicalSurfaces.h"
#include "model/Format.h"
#include "sim/PaperCases.h"
#include "study/StudySpec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace hsmc::core {

namespace {

// "₁₂" for 12: the subscript digits of U+2080…U+2089, three bytes each in UTF-8.
std::string subscript(int n)
{
    std::string out;
    for (const char d : std::to_string(n)) {
        out += "\xE2\x82";
        out += static_cast<char>(0x80 + (d - '0'));
    }
    return out;
}

std::string fixed(double v, int decimals)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// A range around a positive nominal value; its ends ordered whatever the value's sign.
std::pair<double, double> around(double paper, double lo, double hi)
{
    const double a = paper * lo, b = paper * hi;
    return {std::min(a, b), std::max(a, b)};
}

void controllerVariables(const Plant& plant, const ControllerParams& p, std::vector<StudyVariableInfo>& out)
{
    const SubVec bounds = plant.slopeBounds();
    for (const std::string& name : parameterNames(p.n)) {
        const double paper = *getParameter(p, name);
        StudyVariableInfo v{name, name, "", paper, 0.0, 1.0};
        const char stem = name[0];
        const int index = std::isdigit(static_cast<unsigned char>(name.back())) ? name.back() - '0' : 0;
        if (name.rfind("lqr_q", 0) == 0) {
            // The baselines' ranges keep to what their theory allows: Q ≥ 0, R > 0, a_i ≠ 0 (one
            // sign), K ≥ 0, φ > 0, the super-twisting gains ≥ 0.
            v.label = "q" + subscript(index) + " (LQR state weight)";
            v.lo = 0.0;
            v.hi = std::max(1.0, 10.0 * paper);
        } else if (name == "lqr_r") {
            v.label = "R (LQR input weight)";
            std::tie(v.lo, v.hi) = around(paper, 0.1, 10.0);
        } else if (name.rfind("smc_a", 0) == 0) {
            v.label = "a" + subscript(index) + " (SMC surface weight)";
            std::tie(v.lo, v.hi) = around(paper, 0.5, 1.5);
        } else if (name == "smc_k") {
            v.label = "K (SMC switching gain)";
            v.lo = 0.0;
            v.hi = std::max(1.0, 4.0 * paper);
        } else if (name == "smc_phi") {
            v.label = "φ (SMC boundary-layer width)";
            std::tie(v.lo, v.hi) = around(paper, 0.1, 10.0);
        } else if (name == "st_k1" || name == "st_k2") {
            v.label = name == "st_k1" ? "k₁ (super-twisting proportional gain)" : "k₂ (super-twisting integral gain)";
            std::tie(v.lo, v.hi) = around(paper, 0.25, 2.0);
        } else if (name.rfind("lambda", 0) == 0) {
            v.label = "λ" + subscript(index) + " (layer weight)";
            std::tie(v.lo, v.hi) = around(paper, 0.5, 1.5);
        } else if (name.rfind("dbar", 0) == 0) {
            v.label = "d̄" + subscript(index) + " (assumed mismatch bound)";
            v.lo = 0.0;
            v.hi = std::max(0.5, 2.0 * paper);
        } else if (name == "k") {
            v.label = "k (reaching gain)";
            v.unit = "1/s";
            std::tie(v.lo, v.hi) = around(paper, 0.25, 2.0);
        } else if (name == "eta") {
            v.label = "η (switching gain)";
            std::tie(v.lo, v.hi) = around(paper, 0.25, 2.0);
        } else if (name == "k1") {
            v.label = "k₁ (fuzzy gain)";
            v.lo = 1e-3;
            v.hi = 1.0;
        } else if (name == "s_scale") {
            v.label = "S_scale (fuzzy input scale)";
            std::tie(v.lo, v.hi) = around(paper, 0.1, 10.0);
        } else if (stem == 'c') {
            v.label = "c" + subscript(index) + " (slope of s" + subscript(index) + ")";
            v.unit = "1/s";
            // Around the paper's slope, up to its bound c_i0 (SPEC eq. 4) when that is near: the
            // Pendubot's c_10 = 66.97 is eleven times the paper's c1, and its runs already fail
            // from c1 ≈ 7.5, so a range up to the bound would be almost all failure.
            const double bound = bounds[index - 1];
            v.lo = 0.7 * paper;
            v.hi = bound > v.lo ? std::min(bound, 1.3 * paper) : 1.3 * paper;
        } else if (stem == 'p') {
            v.label = "p" + subscript(index) + " (fuzzy peak " + std::to_string(index) + ")";
            v.lo = paper - 0.15;
            v.hi = paper + 0.15;
        } else if (stem == 'y') {
            v.label = "y" + subscript(index) + " (fuzzy output " + std::to_string(index) + ")";
            v.lo = 0.0;
            v.hi = std::max(1.0, 2.0 * paper);
        }
        out.push_back(std::move(v));
    }
}

void simulationVariables(const Plant& plant, const Scenario& paper, std::vector<StudyVariableInfo>& out)
{
    const SimulationConfig& c = paper.sim;
    const TruePlant& t = paper.truePlant;
    bool onlyAngles = true;
    for (int j = 0; j < plant.states(); j += 2) onlyAngles = onlyAngles && plant.stateUnit(j) == "rad";
    const std::string accel = onlyAngles ? "rad/s²" : "rad/s² or m/s²";
    out.push_back({"amplitude", "disturbance amplitude A", accel, c.amplitude, 0.0, 0.5});
    out.push_back({"seed", "disturbance seed", "", static_cast<double>(c.seed), 1.0, 100.0});
    out.push_back({"ts", "sample period Ts", "s", c.ts, 0.5e-3, 5e-3});
    out.push_back({"substeps", "integration steps per sample", "", static_cast<double>(c.substeps), 1.0, 16.0});
    out.push_back({"abs_tol", "absolute tolerance", "", c.absTol, 1e-12, 1e-6});
    out.push_back({"rel_tol", "relative tolerance", "", c.relTol, 1e-12, 1e-6});
    out.push_back({"divergence_limit", "divergence limit", "", c.divergenceLimit, 1e2, 1e4});
    out.push_back({"angle_limit", "angle limit (fall)", "rad", c.angleLimit, std::numbers::pi / 4, std::numbers::pi});
    if (!onlyAngles) out.push_back({"track_limit", "track limit (fall)", "m", c.trackLimit, 0.5, 2.0});
    for (const PlantParameter& p : plant.parameters())
        out.push_back({"err." + p.name, "error of " + p.name, "", 0.0, -0.2, 0.2});
    const std::string torque(plant.inputUnit());
    for (int i = 0; i < plant.subsystems(); ++i) {
        const bool cart = plant.jointKey(i) == "cart";
        const std::string where = " at " + std::string(plant.jointKey(i));
        out.push_back({"fric.v" + std::to_string(i + 1), "viscous friction" + where, cart ? "N·s/m" : "N·m·s/rad",
                       t.friction.viscous[i], 0.0, 0.1});
        out.push_back({"fric.c" + std::to_string(i + 1), "Coulomb friction" + where, cart ? "N" : "N·m",
                       t.friction.coulomb[i], 0.0, 0.1});
    }
    out.push_back({"fric.v_s", "Coulomb smoothing velocity", "", t.friction.smoothing, 1e-3, 0.1});
    out.push_back({"u_max", "input limit |u| ≤ u_max", torque, t.uMax, 1.0, 50.0});
    out.push_back({"lag", "actuator time constant τ", "s", t.lag, 0.0, 0.02});
    out.push_back({"actuation_delay", "actuation delay", "samples", 0.0, 0.0, 10.0});
    out.push_back({"measurement_delay", "measurement delay", "samples", 0.0, 0.0, 10.0});
    for (int j = 0; j < plant.states(); ++j)
        out.push_back({"sigma" + std::to_string(j + 1), "noise σ of x" + subscript(j + 1), plant.stateUnit(j),
                       t.noiseSigma[j], 0.0, 0.01});
    out.push_back({"counts_per_rev", "encoder counts per revolution", "", t.countsPerRev, 256.0, 16384.0});
    if (!onlyAngles) out.push_back({"counts_per_metre", "encoder counts per metre", "", t.countsPerMetre, 1e3, 1e6});
}

}  // namespace

std::vector<StudyVariableInfo> studyVariables(std::string_view plantId)
{
    const auto plant = makePlant(plantId);  // throws std::invalid_argument for an unknown plant
    const Scenario paper = Scenario::paper(plantId);
    std::vector<StudyVariableInfo> out;
    controllerVariables(*plant, paper.lanes[0].params, out);
    simulationVariables(*plant, paper, out);
    for (int j = 0; j < plant->states(); ++j) {
        const double x = paper.x0[j];
        out.push_back(
            {"x0." + std::to_string(j + 1), "x" + subscript(j + 1) + "(0)", plant->stateUnit(j), x, x - 0.2, x + 0.2});
    }
    return out;
}

std::optional<StudyVariableInfo> studyVariable(std::string_view plantId, std::string_view name)
{
    for (StudyVariableInfo& v : studyVariables(plantId))
        if (v.name == name) return std::move(v);
    return std::nullopt;
}

double singularLambda1(const Plant& plant, const ControllerParams& p)
{
    if (p.n < 2) return std::numeric_limits<double>::quiet_NaN();
    // Σ alpha_i b_i(0) is linear in lambda_1 (alpha_1 = lambda_1·…, the rest do not hold it):
    // two evaluations give its root.
    const Dynamics fb = plant.dynamics(State{});
    auto denominator = [&](double lambda1) {
        ControllerParams q = p;
        q.lambda[0] = lambda1;
        const SubVec a = HierarchicalSurfaces::alpha(q);
        double den = 0.0;
        for (int i = 0; i < q.n; ++i) den += a[i] * fb.b[i];
        return den;
    };
    const double d0 = denominator(0.0);
    const double slope = denominator(1.0) - d0;
    if (slope == 0.0) return std::numeric_limits<double>::quiet_NaN();
    return -d0 / slope;
}

std::vector<StudyGuide> studyGuides(const StudySpec& s)
{
    std::vector<StudyGuide> out;
    if (s.form != StudyForm::Grid || s.base.lanes.empty()) return out;
    std::shared_ptr<const Plant> plant;
    try {
        plant = makePlant(s.base.plant, s.base.plantParams);
    } catch (const std::invalid_argument&) {
        return out;  // validate(s) says why; a map of it draws no guides
    }
    const SubVec bounds = plant->slopeBounds();
    for (std::size_t a = 0; a < s.axes.size() && a < 2; ++a) {
        const std::string& name = s.axes[a].name;
        if (name.size() >= 2 && name[0] == 'c' && std::all_of(name.begin() + 1, name.end(), ::isdigit)) {
            const int i = std::stoi(name.substr(1));
            if (i >= 1 && i <= plant->subsystems())
                out.push_back({a, bounds[i - 1], "c" + subscript(i) + subscript(0) + " = " + fixed(bounds[i - 1], 2)});
        } else if (name == "lambda1") {
            const double l1 = singularLambda1(*plant, s.base.lanes[0].params);
            if (std::isfinite(l1)) out.push_back({a, l1, "λ₁ = " + fixed(l1, 3) + " (singular law)"});
        }
    }
    return out;
}

}  // namespace hsmc::core
