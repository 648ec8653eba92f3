// SPDX-License-Identifier: MIT
#include "sim/EventEdits.h"

#include "model/Format.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>
#include <map>

namespace hsmc::core {

namespace {

// The value `name` is set to in a list of assignments, or `otherwise`.
std::string valueIn(const std::vector<Assignment>& list, std::string_view name, std::string otherwise)
{
    for (const Assignment& a : list)
        if (a.name == name) return a.value;
    return otherwise;
}

// Bit-exact inequality: -0.0 and 0.0 differ, so an edit between them is recorded too.
bool differs(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) != 0;
}

std::optional<std::uint64_t> parseWhole(std::string_view text)
{
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc{} || ptr != text.data() + text.size()) return std::nullopt;
    return v;
}

std::string where(const Event& e)
{
    return "event @" + std::to_string(e.sample) + ": ";
}

// One simulation setting of sim/EventLog.h set from its text; why it cannot be, or nullopt.
std::optional<std::string> setSetting(SimulationConfig& c, const Assignment& a)
{
    const std::string& v = a.value;
    auto number = [&](double& field) -> std::optional<std::string> {
        const auto x = parseNumber(v);
        if (!x) return a.name + ": '" + v + "' is not a finite number";
        field = *x;
        return std::nullopt;
    };
    if (a.name == "ts") return number(c.ts);
    if (a.name == "amplitude") return number(c.amplitude);
    if (a.name == "abs_tol") return number(c.absTol);
    if (a.name == "rel_tol") return number(c.relTol);
    if (a.name == "divergence_limit") return number(c.divergenceLimit);
    if (a.name == "angle_limit") return number(c.angleLimit);
    if (a.name == "track_limit") return number(c.trackLimit);
    if (a.name == "substeps") {
        const auto n = parseWhole(v);
        if (!n || *n > 10000) return "substeps: '" + v + "' is not a whole number between 1 and 10000";
        c.substeps = static_cast<int>(*n);
        return std::nullopt;
    }
    if (a.name == "seed") {
        const auto n = parseWhole(v);
        if (!n) return "seed: '" + v + "' is not a whole number ≥ 0";
        c.seed = *n;
        return std::nullopt;
    }
    if (a.name == "integrator") {
        if (v == "rk4")
            c.integrator = Integrator::Rk4;
        else if (v == "controlled")
            c.integrator = Integrator::Controlled;
        else
            return "integrator: '" + v + "' is not rk4 or controlled";
        return std::nullopt;
    }
    if (a.name == "disturbance") {
        if (v == "on")
            c.disturbance = true;
        else if (v == "off")
            c.disturbance = false;
        else
            return "disturbance: '" + v + "' is not on or off";
        return std::nullopt;
    }
    return "unknown simulation setting '" + a.name +
           "' (ts, substeps, integrator, abs_tol, rel_tol, disturbance, amplitude, seed, divergence_limit, "
           "angle_limit, track_limit)";
}

// "v3" with prefix "v" and 3 ≤ count: 2 (0-based); −1 when name is not that.
int indexed(std::string_view name, std::string_view prefix, int count)
{
    if (name.substr(0, prefix.size()) != prefix) return -1;
    const auto n = parseWhole(name.substr(prefix.size()));
    return n && *n >= 1 && *n <= static_cast<std::uint64_t>(count) ? static_cast<int>(*n) - 1 : -1;
}

// One true-plant setting of sim/EventLog.h set from its text. known is false when a.name is not
// a true-plant name; the ranges are the plant's to judge (core::validate(TruePlant, Plant)).
std::optional<std::string> setTruth(TruePlant& t, const Assignment& a, bool& known)
{
    known = true;
    const std::string& v = a.name;
    const auto x = parseNumber(a.value);
    auto number = [&](double& field) -> std::optional<std::string> {
        if (!x) return a.name + ": '" + a.value + "' is not a finite number";
        field = *x;
        return std::nullopt;
    };
    auto samples = [&](int& field) -> std::optional<std::string> {
        const auto n = parseWhole(a.value);
        if (!n || *n > static_cast<std::uint64_t>(kMaxDelaySamples))
            return a.name + ": '" + a.value + "' is not a whole number of samples from 0 to " +
                   std::to_string(kMaxDelaySamples);
        field = static_cast<int>(*n);
        return std::nullopt;
    };
    if (v.rfind("err.", 0) == 0 && v.size() > 4) return number(t.error[v.substr(4)]);
    if (const int i = indexed(v, "fric.v", kMaxSubsystems); i >= 0) return number(t.friction.viscous[i]);
    if (const int i = indexed(v, "fric.c", kMaxSubsystems); i >= 0) return number(t.friction.coulomb[i]);
    if (v == "fric.v_s") return number(t.friction.smoothing);
    if (const int j = indexed(v, "sigma", kMaxStates); j >= 0) return number(t.noiseSigma[j]);
    if (v == "u_max") return number(t.uMax);
    if (v == "lag") return number(t.lag);
    if (v == "counts_per_rev") return number(t.countsPerRev);
    if (v == "counts_per_metre") return number(t.countsPerMetre);
    if (v == "actuation_delay") return samples(t.actuationDelay);
    if (v == "measurement_delay") return samples(t.measurementDelay);
    if (v == "measurement") {
        if (a.value == "exact")
            t.measurement = Measurement::Exact;
        else if (a.value == "noise")
            t.measurement = Measurement::Noise;
        else if (a.value == "quantised")
            t.measurement = Measurement::Quantised;
        else
            return "measurement: '" + a.value + "' is not exact, noise or quantised";
        return std::nullopt;
    }
    known = false;
    return std::nullopt;
}

}  // namespace

std::optional<std::string> applyEdit(const Event& e, std::span<ControllerParams> lanes, SimulationConfig& config)
{
    TruePlant scratch;  // true-plant names are read, and their values dropped
    return applyEdit(e, lanes, config, scratch);
}

std::optional<std::string> applyEdit(const Event& e, std::span<ControllerParams> lanes, SimulationConfig& config,
                                     TruePlant& truth)
{
    if (e.kind != EventKind::Edit) return where(e) + "only edit events change values";
    if (e.changes.empty()) return where(e) + "an edit with no change";
    if (e.lanes == 0) {
        SimulationConfig next = config;
        TruePlant nextTruth = truth;
        for (const Assignment& a : e.changes) {
            bool truthName = false;
            if (auto why = setTruth(nextTruth, a, truthName)) return where(e) + *why;
            if (truthName) continue;
            if (auto why = setSetting(next, a)) return where(e) + *why;
        }
        if (auto why = validate(next)) return where(e) + *why;
        config = next;
        truth = nextTruth;
        return std::nullopt;
    }
    if (lanes.size() < 32 && (e.lanes >> lanes.size()) != 0)
        return where(e) + "lanes=" + std::to_string(e.lanes) + " names a lane the run does not have (it has " +
               std::to_string(lanes.size()) + ")";
    // Every lane is edited on a copy first, so a refusal in the last lane leaves the first alone.
    std::vector<ControllerParams> next(lanes.begin(), lanes.end());
    for (std::size_t i = 0; i < next.size(); ++i) {
        if (!(e.lanes & (1u << i))) continue;
        const std::string lane = "lane " + std::to_string(i + 1) + ": ";
        std::vector<std::pair<std::string, double>> values;
        for (const Assignment& a : e.changes) {
            if (a.name == "mismatch") {
                const auto m = mismatchFromString(a.value);
                if (!m) return where(e) + lane + "mismatch: '" + a.value + "' is not sgn, sat or none";
                next[i].mismatch = *m;
                continue;
            }
            const auto x = parseNumber(a.value);
            if (!x) return where(e) + lane + a.name + ": '" + a.value + "' is not a finite number";
            values.emplace_back(a.name, *x);
        }
        // All values of the event at once: two fuzzy peaks may move past each other in one edit.
        if (auto why = setParameters(next[i], values)) return where(e) + lane + *why;
    }
    std::copy(next.begin(), next.end(), lanes.begin());
    return std::nullopt;
}

std::vector<Assignment> diff(const TruePlant& before, const TruePlant& after)
{
    std::vector<Assignment> out;
    auto number = [&](const std::string& name, double a, double b) {
        if (differs(a, b)) out.push_back({name, num(b)});
    };
    // Every parameter either names, in name order; an error that is not listed is zero.
    std::map<std::string, std::pair<double, double>> errors;
    for (const auto& [name, e] : before.error) errors[name].first = e;
    for (const auto& [name, e] : after.error) errors[name].second = e;
    for (const auto& [name, e] : errors) number("err." + name, e.first, e.second);
    for (int i = 0; i < kMaxSubsystems; ++i) {
        number("fric.v" + std::to_string(i + 1), before.friction.viscous[i], after.friction.viscous[i]);
        number("fric.c" + std::to_string(i + 1), before.friction.coulomb[i], after.friction.coulomb[i]);
    }
    number("fric.v_s", before.friction.smoothing, after.friction.smoothing);
    number("u_max", before.uMax, after.uMax);
    number("lag", before.lag, after.lag);
    if (before.actuationDelay != after.actuationDelay)
        out.push_back({"actuation_delay", std::to_string(after.actuationDelay)});
    if (before.measurementDelay != after.measurementDelay)
        out.push_back({"measurement_delay", std::to_string(after.measurementDelay)});
    if (before.measurement != after.measurement)
        out.push_back({"measurement", after.measurement == Measurement::Noise       ? "noise"
                                      : after.measurement == Measurement::Quantised ? "quantised"
                                                                                    : "exact"});
    for (int j = 0; j < kMaxStates; ++j)
        number("sigma" + std::to_string(j + 1), before.noiseSigma[j], after.noiseSigma[j]);
    number("counts_per_rev", before.countsPerRev, after.countsPerRev);
    number("counts_per_metre", before.countsPerMetre, after.countsPerMetre);
    return out;
}

std::string valueOf(const TruePlant& t, std::string_view name)
{
    // Against a true plant no value equals (NaN differs bitwise from every number), diff lists them all.
    TruePlant none;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    none.friction.viscous.fill(nan);
    none.friction.coulomb.fill(nan);
    none.noiseSigma.fill(nan);
    none.friction.smoothing = none.uMax = none.lag = none.countsPerRev = none.countsPerMetre = nan;
    none.actuationDelay = none.measurementDelay = -1;
    none.measurement = static_cast<Measurement>(-1);
    return valueIn(diff(none, t), name, name.substr(0, 4) == "err." ? "0" : "?");
}

std::string describe(const Event& e, std::span<const std::string> laneNames)
{
    std::string who;
    if (e.lanes == 0) who = "simulation";
    for (std::size_t i = 0; i < laneNames.size() && i < 32; ++i)
        if (e.lanes & (1u << i)) who += (who.empty() ? "" : ", ") + laneNames[i];
    std::string what;
    for (const Assignment& a : e.changes) what += (what.empty() ? "" : ", ") + a.name + " = " + a.value;
    return who + ": " + what;
}

std::vector<Assignment> diff(const ControllerParams& before, const ControllerParams& after)
{
    std::vector<Assignment> out;
    for (const std::string& name : parameterNames(after.n)) {
        const double a = getParameter(before, name).value_or(0.0);
        const double b = *getParameter(after, name);
        if (differs(a, b)) out.push_back({name, num(b)});
    }
    if (before.mismatch != after.mismatch) out.push_back({"mismatch", std::string(toString(after.mismatch))});
    return out;
}

std::vector<Assignment> diff(const SimulationConfig& before, const SimulationConfig& after)
{
    std::vector<Assignment> out;
    auto number = [&](const char* name, double a, double b) {
        if (differs(a, b)) out.push_back({name, num(b)});
    };
    number("ts", before.ts, after.ts);
    if (before.substeps != after.substeps) out.push_back({"substeps", num(after.substeps)});
    if (before.integrator != after.integrator)
        out.push_back({"integrator", after.integrator == Integrator::Rk4 ? "rk4" : "controlled"});
    number("abs_tol", before.absTol, after.absTol);
    number("rel_tol", before.relTol, after.relTol);
    if (before.disturbance != after.disturbance) out.push_back({"disturbance", after.disturbance ? "on" : "off"});
    number("amplitude", before.amplitude, after.amplitude);
    if (before.seed != after.seed) out.push_back({"seed", std::to_string(after.seed)});
    number("divergence_limit", before.divergenceLimit, after.divergenceLimit);
    number("angle_limit", before.angleLimit, after.angleLimit);
    number("track_limit", before.trackLimit, after.trackLimit);
    return out;
}

std::string valueOf(const SimulationConfig& c, std::string_view name)
{
    // A config that differs from c in every setting (NaN differs from every number), so diff lists them all.
    SimulationConfig none;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    none.ts = none.absTol = none.relTol = none.amplitude = nan;
    none.divergenceLimit = none.angleLimit = none.trackLimit = nan;
    none.substeps = c.substeps + 1;
    none.integrator = c.integrator == Integrator::Rk4 ? Integrator::Controlled : Integrator::Rk4;
    none.disturbance = !c.disturbance;
    none.seed = c.seed + 1;
    return valueIn(diff(none, c), name, "?");
}

}  // namespace hsmc::core
