// SPDX-License-Identifier: MIT
#include "sim/TruePlant.h"

#include "model/Format.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace hsmc::core {

bool TruePlant::exactModel() const
{
    return std::all_of(error.begin(), error.end(), [](const auto& e) { return e.second == 0.0; });
}

bool TruePlant::ideal() const
{
    return exactModel() && !friction.on() && uMax == 0.0 && lag == 0.0 && actuationDelay == 0 &&
           measurementDelay == 0 && measurement == Measurement::Exact;
}

std::string describe(const TruePlant& t, const Plant& nominal)
{
    if (t.ideal()) return "the plant is its model";
    std::vector<std::string> parts;
    std::string errors;
    for (const auto& [name, e] : t.error) {
        if (e == 0.0) continue;
        if (!errors.empty()) errors += ", ";
        // Percent to 0.1, with a real minus sign.
        const double pct = std::round(e * 1000.0) / 10.0;
        errors += name + (pct < 0.0 ? " \u2212" : " +") + num(std::abs(pct)) + " %";
    }
    if (!errors.empty()) parts.push_back(errors);
    if (t.friction.on()) {
        std::string where;
        for (int i = 0; i < nominal.subsystems(); ++i) {
            if (t.friction.viscous[i] == 0.0 && t.friction.coulomb[i] == 0.0) continue;
            if (!where.empty()) where += ", ";
            where += std::string(nominal.jointKey(i));
        }
        parts.push_back("friction at " + where);
    }
    if (t.uMax > 0.0) parts.push_back("|u| \u2264 " + num(t.uMax) + " " + std::string(nominal.inputUnit()));
    auto samples = [](int n) { return num(n) + (n == 1 ? " sample" : " samples"); };
    if (t.actuationDelay > 0) parts.push_back("actuation delay " + samples(t.actuationDelay));
    if (t.lag > 0.0) parts.push_back("lag \u03c4 = " + num(t.lag * 1000.0) + " ms");
    if (t.measurementDelay > 0) parts.push_back("measurement delay " + samples(t.measurementDelay));
    if (t.measurement == Measurement::Noise) parts.push_back("measurement noise");
    if (t.measurement == Measurement::Quantised) parts.push_back("encoders " + num(t.countsPerRev) + " counts/rev");
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
    return out;
}

namespace {
bool finiteAtLeast0(double v)
{
    return std::isfinite(v) && v >= 0.0;
}
}  // namespace

std::optional<std::string> validate(const TruePlant& t, const Plant& nominal)
{
    const auto params = nominal.parameters();
    std::string known;
    for (const auto& p : params) known += (known.empty() ? "" : ", ") + p.name;
    for (const auto& [name, e] : t.error) {
        // A structured binding is not captured by a lambda before clang 16 (the fuzz build's clang 14).
        const std::string& key = name;
        const bool found = std::any_of(params.begin(), params.end(), [&](const auto& p) { return p.name == key; });
        if (!found)
            return "true plant: unknown parameter '" + name + "' for the " + std::string(nominal.displayName()) +
                   " (known: " + known + ")";
        if (!std::isfinite(e) || e <= -1.0 || e > 10.0)
            return "true plant: the error of " + name +
                   " must be a relative error above −1 (−100 %) and at most 10 (+1000 %)";
    }
    const int n = nominal.subsystems();
    const Friction& f = t.friction;
    for (int i = 0; i < kMaxSubsystems; ++i) {
        const std::string where = i < n ? std::string(nominal.jointKey(i)) : "subsystem " + num(i + 1);
        if (!finiteAtLeast0(f.viscous[i]) || !finiteAtLeast0(f.coulomb[i]))
            return "friction at " + where + ": viscous and Coulomb coefficients must be finite numbers ≥ 0";
        if (i >= n && (f.viscous[i] != 0.0 || f.coulomb[i] != 0.0))
            return "friction: the " + std::string(nominal.displayName()) + " has " + num(n) + " joints";
    }
    if (!std::isfinite(f.smoothing) || !(f.smoothing > 0.0))
        return std::string("friction: the Coulomb smoothing velocity v_s must be a finite number > 0");
    if (!finiteAtLeast0(t.uMax)) return std::string("u_max must be a finite number ≥ 0 (0: no limit)");
    if (!finiteAtLeast0(t.lag)) return std::string("the actuator lag τ must be a finite number ≥ 0 s (0: none)");
    if (t.actuationDelay < 0 || t.actuationDelay > kMaxDelaySamples || t.measurementDelay < 0 ||
        t.measurementDelay > kMaxDelaySamples)
        return "a delay must be 0 to " + num(kMaxDelaySamples) + " samples";
    for (int j = 0; j < kMaxStates; ++j) {
        if (!finiteAtLeast0(t.noiseSigma[j])) return "noise: σ of x" + num(j + 1) + " must be a finite number ≥ 0";
        if (j >= nominal.states() && t.noiseSigma[j] != 0.0)
            return "noise: the " + std::string(nominal.displayName()) + " has " + num(nominal.states()) + " states";
    }
    if (t.measurement == Measurement::Quantised && (!std::isfinite(t.countsPerRev) || !(t.countsPerRev >= 1.0) ||
                                                    !std::isfinite(t.countsPerMetre) || !(t.countsPerMetre >= 1.0)))
        return std::string("quantisation: counts per revolution and per metre must be finite numbers ≥ 1");
    return std::nullopt;
}

std::shared_ptr<const Plant> makeTruePlant(const std::shared_ptr<const Plant>& nominal, const TruePlant& t)
{
    if (!nominal) throw std::invalid_argument("no plant");
    if (auto why = validate(t, *nominal)) throw std::invalid_argument(*why);
    if (t.exactModel()) return nominal;
    std::map<std::string, double> values;
    for (const auto& p : nominal->parameters()) {
        auto it = t.error.find(p.name);
        values[p.name] = it == t.error.end() ? p.value : p.value * (1.0 + it->second);
    }
    try {
        return makePlant(nominal->id(), values);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("true plant: ") + e.what());
    }
}

void addFriction(const Plant& plant, const Friction& friction, const State& x, State& dxdt)
{
    const int n = plant.subsystems();
    SubVec Q{};
    for (int i = 0; i < n; ++i) Q[i] = friction.force(i, x[2 * i + 1]);
    const SubVec a = plant.forcedAcceleration(x, Q);
    for (int i = 0; i < n; ++i) dxdt[2 * i + 1] += a[i];
}

double GaussianSource::next()
{
    if (spare_) {
        spare_ = false;
        return spareValue_;
    }
    // r1 in (0, 1] so its logarithm is finite; r2 in [0, 1).
    const double r1 = static_cast<double>((gen_() >> 11) + 1) * 0x1.0p-53;
    const double r2 = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(r1));
    const double angle = 2.0 * std::numbers::pi * r2;
    spareValue_ = radius * std::sin(angle);
    spare_ = true;
    return radius * std::cos(angle);
}

std::uint64_t noiseSeed(std::uint64_t runSeed)
{
    // splitmix64's finaliser: a well-mixed, fixed function of the run seed.
    std::uint64_t z = runSeed + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace hsmc::core
