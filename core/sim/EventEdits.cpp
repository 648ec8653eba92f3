// SPDX-License-Identifier: MIT
#include "sim/EventEdits.h"

#include "model/Format.h"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace hsmc::core {

namespace {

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

}  // namespace

std::optional<std::string> applyEdit(const Event& e, std::span<ControllerParams> lanes, SimulationConfig& config)
{
    if (e.kind != EventKind::Edit) return where(e) + "only edit events change values";
    if (e.changes.empty()) return where(e) + "an edit with no change";
    if (e.lanes == 0) {
        SimulationConfig next = config;
        for (const Assignment& a : e.changes)
            if (auto why = setSetting(next, a)) return where(e) + *why;
        if (auto why = validate(next)) return where(e) + *why;
        config = next;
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

}  // namespace hsmc::core
