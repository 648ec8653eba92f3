// SPDX-License-Identifier: MIT
// A study's cells: their count, values, seeds and scenarios, and the order a map fills in.
// The variables a study may vary, their defaults and the guides of a map: StudyVariables.cpp.
#include "study/StudySpec.h"

#include "control/ControllerKind.h"
#include "model/Format.h"
#include "sim/EventEdits.h"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <span>
#include <stdexcept>

namespace hsmc::core {

namespace {

// splitmix64's finaliser (Steele, Lea & Flood 2014): a bijective mix of 64 bits, so distinct keys
// give distinct, well spread outputs. Used as a counter-based generator: no state is carried from
// one draw to the next, so a draw depends only on its key.
std::uint64_t mix(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// The random word keyed by (seed, cell, stream): chained mixing so that every part of the key
// reaches every bit (a plain xor of the parts would make (s, i) and (s ^ d, i ^ d) collide).
std::uint64_t draw(std::uint64_t seed, std::uint64_t cell, std::uint64_t stream)
{
    return mix(mix(mix(seed) ^ cell) ^ stream);
}

// A uniform number strictly inside (0, 1): the top 53 bits, centred in their interval, so the
// normal quantile never meets 0 or 1.
double open01(std::uint64_t word)
{
    return (static_cast<double>(word >> 11) + 0.5) * 0x1.0p-53;
}

// Streams of the disturbance seed and of the variables' draws never share a key.
constexpr std::uint64_t kSeedStream = 0;
std::uint64_t variableStream(std::size_t variable)
{
    return 1 + variable;
}

double axisValue(const GridAxis& a, int k)
{
    // Both ends exactly: the user's lo and hi, not lo + (hi − lo)·1 with its rounding.
    if (k <= 0) return a.lo;
    if (k >= a.points - 1) return a.hi;
    const double t = static_cast<double>(k) / static_cast<double>(a.points - 1);
    if (a.spacing == Spacing::Log) return std::exp(std::log(a.lo) + t * (std::log(a.hi) - std::log(a.lo)));
    return a.lo + t * (a.hi - a.lo);
}

bool isX0(std::string_view name)
{
    return name.substr(0, 3) == "x0.";
}

// The base with the named values applied, and the seed rule; or why the scenario refuses them.
CellScenario applyValues(const StudySpec& s, std::span<const std::string> names, std::span<const double> values,
                         std::uint64_t seed)
{
    CellScenario out{s.base, std::nullopt};
    Scenario& sc = out.scenario;
    sc.sim.seed = seed;
    const std::vector<std::string> controllerNames = parameterNames(sc.lanes.empty() ? 2 : sc.lanes[0].params.n);
    std::vector<std::pair<std::string, double>> controller;
    Event settings;  // mask 0: the simulation settings and the true plant
    for (std::size_t v = 0; v < names.size(); ++v) {
        const std::string& name = names[v];
        const double x = values[v];
        if (std::find(controllerNames.begin(), controllerNames.end(), name) != controllerNames.end()) {
            controller.emplace_back(name, x);
        } else if (isX0(name)) {
            const auto j = parseNumber(name.substr(3));
            const int states = 2 * (sc.lanes.empty() ? 2 : sc.lanes[0].params.n);
            if (!j || *j != std::floor(*j) || *j < 1 || *j > states) {
                out.refused = name + " is not a component of the initial state (x0.1 … x0." + num(states) + ")";
                return out;
            }
            sc.x0[static_cast<std::size_t>(*j) - 1] = x;
        } else {
            settings.changes.push_back({name, num(x)});
        }
    }
    for (std::size_t l = 0; l < sc.lanes.size(); ++l) {
        Lane& lane = sc.lanes[l];
        std::vector<std::pair<std::string, double>> mine;
        for (const auto& nv : controller)
            if (controllerReads(lane.controller, nv.first)) mine.push_back(nv);
        if (mine.empty()) continue;
        if (auto why = setParameters(lane.params, mine)) {
            const ControllerKind* kind = findControllerKind(lane.controller);
            out.refused = (kind ? std::string(kind->displayName) : lane.controller) + ": " + *why;
            return out;
        }
    }
    if (!settings.changes.empty()) {
        if (auto why = applyEdit(settings, std::span<ControllerParams>{}, sc.sim, sc.truePlant)) {
            // applyEdit names the event ("event @0: "); a study cell is not an event.
            const std::string prefix = "event @0: ";
            out.refused = why->rfind(prefix, 0) == 0 ? why->substr(prefix.size()) : *why;
            return out;
        }
    }
    if (auto why = validate(sc)) out.refused = *why;
    return out;
}

std::vector<std::size_t> axisSizes(const StudySpec& s)
{
    std::vector<std::size_t> n;
    for (const GridAxis& a : s.axes) n.push_back(a.points > 0 ? static_cast<std::size_t>(a.points) : 0);
    if (n.empty()) n.push_back(0);
    if (n.size() == 1) n.push_back(1);
    return n;
}

std::string describeValues(std::span<const std::string> names, std::span<const double> values)
{
    std::string out;
    for (std::size_t v = 0; v < names.size(); ++v) out += (v ? ", " : "") + names[v] + " = " + num(values[v]);
    return out;
}

std::optional<std::string> checkName(const StudySpec& s, const std::string& name, const std::string& where,
                                     std::set<std::string>& seen)
{
    if (name.empty()) return where + ": no variable named";
    if (!seen.insert(name).second) return where + ": " + name + " is varied twice";
    if (!studyVariable(s.base.plant, name))
        return where + ": '" + name + "' is not a study variable of this plant (a controller parameter, a " +
               "simulation or true-plant setting, or x0.<j>)";
    const std::vector<std::string> controllerNames = parameterNames(s.base.lanes[0].params.n);
    if (std::find(controllerNames.begin(), controllerNames.end(), name) != controllerNames.end()) {
        bool read = false;
        for (const Lane& lane : s.base.lanes) read = read || controllerReads(lane.controller, name);
        if (!read) return where + ": no controller of the base scenario reads " + name;
    }
    return std::nullopt;
}

}  // namespace

std::size_t cellCount(const StudySpec& s)
{
    if (s.form == StudyForm::MonteCarlo) return s.runs;
    if (s.axes.empty()) return 0;
    std::size_t n = 1;
    for (const GridAxis& a : s.axes) {
        if (a.points <= 0) return 0;
        // Saturate rather than wrap: validate refuses anything above kMaxStudyCells.
        const auto p = static_cast<std::size_t>(a.points);
        n = n > (kMaxStudyCells + 1) / p + 1 ? kMaxStudyCells + 1 : n * p;
    }
    return n;
}

std::vector<std::string> variableNames(const StudySpec& s)
{
    std::vector<std::string> out;
    if (s.form == StudyForm::Grid)
        for (const GridAxis& a : s.axes) out.push_back(a.name);
    else
        for (const RandomVariable& r : s.random) out.push_back(r.name);
    return out;
}

std::vector<double> cellValues(const StudySpec& s, std::size_t i)
{
    std::vector<double> out;
    if (s.form == StudyForm::Grid) {
        const std::vector<std::size_t> n = axisSizes(s);
        std::size_t rest = i;
        for (std::size_t a = 0; a < s.axes.size(); ++a) {
            const std::size_t size = std::max<std::size_t>(n[a], 1);
            out.push_back(axisValue(s.axes[a], static_cast<int>(rest % size)));
            rest /= size;
        }
        return out;
    }
    for (std::size_t v = 0; v < s.random.size(); ++v) {
        const RandomVariable& r = s.random[v];
        const double u = open01(draw(s.seed, i, variableStream(v)));
        if (r.kind == DistributionKind::Uniform) {
            out.push_back(r.a + u * (r.b - r.a));
        } else if (r.b > 0.0) {
            // Inverse CDF: one uniform per draw, so the draw is a function of its key alone.
            out.push_back(boost::math::quantile(boost::math::normal(r.a, r.b), u));
        } else {
            out.push_back(r.a);
        }
    }
    return out;
}

std::uint64_t cellSeed(const StudySpec& s, std::size_t i)
{
    // 53 bits: the seed survives a trip through a JSON number (a double) unchanged.
    const std::uint64_t seed = draw(s.seed, i, kSeedStream) >> 11;
    return seed == 0 ? 1 : seed;
}

CellScenario cellScenario(const StudySpec& s, std::size_t i)
{
    const std::size_t n = cellCount(s);
    if (i >= n)
        return {s.base, "cell " + num(static_cast<double>(i)) + " is outside the study's " +
                            num(static_cast<double>(n)) + " cells"};
    const std::vector<std::string> names = variableNames(s);
    const std::vector<double> values = cellValues(s, i);
    CellScenario out = applyValues(s, names, values, s.perCellSeed ? cellSeed(s, i) : s.base.sim.seed);
    if (out.refused) out.refused = describeValues(names, values) + ": " + *out.refused;
    return out;
}

std::optional<std::string> validate(const StudySpec& s)
{
    if (auto why = validate(s.base)) return "base scenario: " + *why;
    if (!std::isfinite(s.success.settleWithin) || s.success.settleWithin <= 0.0)
        return "success: settle within must be a finite number of seconds > 0";
    std::set<std::string> seen;
    if (s.form == StudyForm::Grid) {
        if (s.axes.empty() || s.axes.size() > 2) return std::string("a grid study has one or two axes");
        for (std::size_t a = 0; a < s.axes.size(); ++a) {
            const GridAxis& ax = s.axes[a];
            const std::string where = a == 0 ? "x axis" : "y axis";
            if (auto why = checkName(s, ax.name, where, seen)) return why;
            if (!std::isfinite(ax.lo) || !std::isfinite(ax.hi))
                return where + " (" + ax.name + "): from and to must be finite numbers";
            if (!(ax.lo < ax.hi))
                return where + " (" + ax.name + "): from (" + num(ax.lo) + ") must be below to (" + num(ax.hi) + ")";
            if (ax.points < 2) return where + " (" + ax.name + "): at least 2 points (it has " + num(ax.points) + ")";
            if (ax.spacing == Spacing::Log && !(ax.lo > 0.0))
                return where + " (" + ax.name + "): a log axis needs from > 0 (it is " + num(ax.lo) + ")";
        }
    } else {
        if (s.runs < 1) return std::string("a Monte-Carlo study needs at least 1 run");
        for (std::size_t v = 0; v < s.random.size(); ++v) {
            const RandomVariable& r = s.random[v];
            const std::string where = "random variable " + num(static_cast<int>(v + 1));
            if (auto why = checkName(s, r.name, where, seen)) return why;
            if (!std::isfinite(r.a) || !std::isfinite(r.b))
                return where + " (" + r.name + "): its parameters must be finite numbers";
            if (r.kind == DistributionKind::Uniform && !(r.a <= r.b))
                return where + " (" + r.name + "): a uniform range needs from ≤ to";
            if (r.kind == DistributionKind::Normal && !(r.b >= 0.0))
                return where + " (" + r.name + "): a standard deviation must be ≥ 0";
        }
    }
    const std::size_t n = cellCount(s);
    if (n > kMaxStudyCells)
        return "the study has more than " + num(static_cast<double>(kMaxStudyCells)) +
               " cells; use fewer points or runs";

    // The corners of the grid, or the ends of the uniform ranges (a normal's mean), must be
    // scenarios the lab can build; a cell that can only be judged by running it is allowed.
    const std::vector<std::string> names = variableNames(s);
    std::vector<std::vector<double>> corners;
    if (s.form == StudyForm::Grid) {
        const std::vector<std::size_t> sizes = axisSizes(s);
        const std::size_t nx = sizes[0], ny = sizes[1];
        for (std::size_t c : {std::size_t{0}, nx - 1, (ny - 1) * nx, ny * nx - 1}) corners.push_back(cellValues(s, c));
    } else {
        std::vector<double> lo, hi;
        for (const RandomVariable& r : s.random) {
            // A normal has no ends: its mean stands for it.
            lo.push_back(r.a);
            hi.push_back(r.kind == DistributionKind::Uniform ? r.b : r.a);
        }
        corners = {lo, hi};
    }
    for (const std::vector<double>& values : corners) {
        const CellScenario c = applyValues(s, names, values, s.base.sim.seed);
        if (c.refused) return describeValues(names, values) + ": " + *c.refused;
    }
    return std::nullopt;
}

std::vector<std::size_t> coarseToFine(const StudySpec& s)
{
    const std::size_t n = cellCount(s);
    std::vector<std::size_t> out;
    if (n > kMaxStudyCells) return out;  // validate refuses the study: there is no order to give
    out.reserve(n);
    if (s.form == StudyForm::MonteCarlo || n == 0) {
        for (std::size_t i = 0; i < n; ++i) out.push_back(i);
        return out;
    }
    const std::vector<std::size_t> sizes = axisSizes(s);
    const std::size_t nx = sizes[0], ny = sizes[1];
    std::size_t stride = 1;
    while (stride * 2 < std::max(nx, ny)) stride *= 2;
    std::vector<bool> taken(n, false);
    for (; stride >= 1; stride /= 2) {
        for (std::size_t iy = 0; iy < ny; iy += stride)
            for (std::size_t ix = 0; ix < nx; ix += stride) {
                const std::size_t i = iy * nx + ix;
                if (taken[i]) continue;
                taken[i] = true;
                out.push_back(i);
            }
        if (stride == 1) break;
    }
    return out;
}

}  // namespace hsmc::core
