// SPDX-License-Identifier: MIT
// The tuner's search box: default ranges from the study's (studyVariable), clipped where the theory
// needs it, and the encodings that keep every point of the box a valid controller.
#include "tune/TuneSpace.h"

#include "control/ControllerKind.h"
#include "control/HierarchicalSurfaces.h"
#include "model/Format.h"
#include "plants/Plant.h"
#include "study/StudySpec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

namespace hsmc::core {

namespace {

// Σ alpha_i b_i(0): the law divides by it (singularLambda1 is where it is 0 in lambda_1).
double denominator(const Plant& plant, const ControllerParams& p)
{
    const Dynamics fb = plant.dynamics(State{});
    const SubVec a = HierarchicalSurfaces::alpha(p);
    double den = 0.0;
    for (int i = 0; i < p.n; ++i) den += a[i] * fb.b[i];
    return den;
}

bool startsWith(const std::string& s, const char* prefix)
{
    return s.rfind(prefix, 0) == 0;
}

int indexOf(const std::string& name)
{
    std::size_t i = name.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(name[i - 1]))) --i;
    return i < name.size() ? std::stoi(name.substr(i)) : 0;
}

std::string join(const std::vector<std::string>& names)
{
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// Six significant digits: a message names a bound, it does not reproduce it bit for bit.
std::string g6(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string range(double lo, double hi)
{
    return "[" + g6(lo) + ", " + g6(hi) + "]";
}

}  // namespace

std::variant<TuneSpace, std::string> TuneSpace::make(const Scenario& base, std::size_t lane,
                                                     const std::vector<FreeRequest>& free)
{
    if (lane >= base.lanes.size()) return std::string("the scenario has no lane ") + num(static_cast<int>(lane + 1));
    if (free.empty()) return std::string("no free parameter to tune");
    const auto plant = makePlant(base.plant, base.plantParams);
    TuneSpace s;
    s.base_ = base.lanes[lane].params;
    s.controller_ = base.lanes[lane].controller;
    const std::vector<std::string> known = core::parameterNames(s.base_.n);
    const SubVec bounds = plant->slopeBounds();
    std::set<std::string> seen;
    int lambdaVariable = -1;
    bool lambda1FromUser = false;
    for (const FreeRequest& r : free) {
        if (!seen.insert(r.name).second) return r.name + " is freed twice";
        if (r.name == "peaks") {
            if (r.lo || r.hi) return std::string("peaks takes no range: it frees p1 … p7 as p1 and six gaps");
            if (s.controller_ != "hrfsmc") return std::string("peaks: only HRFSMC reads the fuzzy peaks");
            for (int j = 1; j <= kFuzzySets; ++j)
                if (seen.count("p" + num(j))) return "p" + num(j) + " and peaks are both free; free peaks alone";
            s.peaksAt_ = static_cast<int>(s.variables_.size());
            const auto& pk = s.base_.fuzzy.peaks;
            s.variables_.push_back({"p1", pk[0] - 0.5, pk[0] + 0.5});
            double widest = 0.0;
            for (int j = 1; j < kFuzzySets; ++j) widest = std::max(widest, pk[j] - pk[j - 1]);
            const double gapHi = std::max(2.0 * widest, 4.0 * kMinPeakGap);
            for (int j = 1; j < kFuzzySets; ++j) {
                s.variables_.push_back({"gap" + num(j), kMinPeakGap, gapHi});
            }
            for (int j = 0; j < kFuzzySets; ++j) {
                s.parameters_.push_back("p" + num(j + 1));
                s.parameterBounds_.emplace_back(pk[0] - 0.5 + j * kMinPeakGap, pk[0] + 0.5 + j * gapHi);
            }
            continue;
        }
        if (std::find(known.begin(), known.end(), r.name) == known.end())
            return "'" + r.name + "' is not a controller parameter (" + join(known) + ", peaks)";
        if (!controllerReads(s.controller_, r.name)) return r.name + ": this controller does not read it";
        const auto info = studyVariable(base.plant, r.name);
        double lo = r.lo.value_or(info ? info->lo : 0.0);
        double hi = r.hi.value_or(info ? info->hi : 1.0);
        const std::string what = r.name + " " + range(lo, hi);
        if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) return what + ": the range needs finite LO < HI";
        const int i = indexOf(r.name);
        if (startsWith(r.name, "c") && r.name != "c") {
            const double bound = bounds[static_cast<std::size_t>(i - 1)];
            // Strictly below c_i0 (SPEC eq. 4): the default stops 0.1 % short of it.
            if (!r.hi) hi = std::min(hi, bound * (1.0 - 1e-3));
            if (!(lo > 0.0)) return what + ": a slope must stay > 0";
            if (!(hi < bound))
                return what + ": the theory needs " + r.name + " < " + r.name + "0 = " + g6(bound) +
                       " (hsmc-cli bounds); lower HI";
            if (!(lo < hi)) return what + ": the range lies past the bound " + r.name + "0 = " + g6(bound);
        } else if (r.name == "k1" || r.name == "s_scale" || r.name == "lqr_r" || r.name == "smc_phi") {
            if (!(lo > 0.0)) return what + ": " + r.name + " must stay > 0";
        } else if (startsWith(r.name, "p")) {
            const auto& pk = s.base_.fuzzy.peaks;
            const int j = i - 1;
            for (int nb : {j - 1, j + 1})
                if (nb >= 0 && nb < kFuzzySets && seen.count("p" + num(nb + 1)))
                    return "p" + num(j + 1) + " and p" + num(nb + 1) +
                           " are neighbours: free them together as 'peaks' so they stay ordered";
            const double below = j > 0 ? pk[j - 1] + kMinPeakGap : -INFINITY;
            const double above = j + 1 < kFuzzySets ? pk[j + 1] - kMinPeakGap : INFINITY;
            if (!r.lo) lo = std::max(lo, below);
            if (!r.hi) hi = std::min(hi, above);
            if (lo < below || hi > above)
                return what + ": p" + num(j + 1) + " must stay between its neighbours " + range(below, above);
        } else if (startsWith(r.name, "smc_a")) {
            // A surface weight may have either sign but not cross 0 (the subsystem would drop out).
            if (!(lo > 0.0 || hi < 0.0)) return what + ": " + r.name + " must not cross 0 (keep LO > 0 or HI < 0)";
        } else if (startsWith(r.name, "lambda")) {
            if (i == 1) {
                lambdaVariable = static_cast<int>(s.variables_.size());
                lambda1FromUser = r.lo || r.hi;
            }
        } else if (!(lo >= 0.0)) {
            return what + ": " + r.name + " must stay ≥ 0";
        }
        s.variables_.push_back({r.name, lo, hi});
        s.parameters_.push_back(r.name);
        s.parameterBounds_.emplace_back(lo, hi);
    }

    // lambda_1 on the base value's side of the singular weight, with a margin.
    ControllerParams corner = s.base_;
    if (lambdaVariable >= 0) {
        TuneVariable& v = s.variables_[static_cast<std::size_t>(lambdaVariable)];
        const double singular = singularLambda1(*plant, s.base_);
        if (std::isfinite(singular)) {
            const double margin = kSingularMargin * std::abs(singular);
            const bool above = s.base_.lambda[0] > singular;
            const double lo = above ? std::max(v.lo, singular + margin) : v.lo;
            const double hi = above ? v.hi : std::min(v.hi, singular - margin);
            if (lambda1FromUser && (lo != v.lo || hi != v.hi))
                return "lambda1 " + range(v.lo, v.hi) + ": the law is singular at lambda1 = " + g6(singular) +
                       "; keep the range " +
                       (above ? "above " + g6(singular + margin) : "below " + g6(singular - margin));
            if (!(lo < hi)) return "lambda1: no room on the base value's side of the singular weight " + g6(singular);
            v.lo = lo;
            v.hi = hi;
            s.parameterBounds_[static_cast<std::size_t>(lambdaVariable)] = {lo, hi};
        }
    }
    // Σ alpha_i b_i(0) is multilinear in the lambdas, so its extremes over the box are at the
    // corners: the same sign as the base's at every corner means no candidate is singular.
    std::vector<std::size_t> lambdas;
    for (std::size_t v = 0; v < s.variables_.size(); ++v)
        if (startsWith(s.variables_[v].name, "lambda")) lambdas.push_back(v);
    const double den0 = denominator(*plant, s.base_);
    for (std::size_t mask = 0; mask < (std::size_t{1} << lambdas.size()); ++mask) {
        for (std::size_t b = 0; b < lambdas.size(); ++b) {
            const TuneVariable& v = s.variables_[lambdas[b]];
            corner.lambda[static_cast<std::size_t>(indexOf(v.name) - 1)] = (mask >> b) & 1 ? v.hi : v.lo;
        }
        const double den = denominator(*plant, corner);
        if (!(den * den0 > 0.0) || std::abs(den) < kSingularMargin * std::abs(den0) * 0.5)
            return std::string(
                "the ranges of the layer weights include a singular law (Σ alpha_i b_i(0) = 0); "
                "narrow them");
    }
    // Every corner of the box must be a controller the lab accepts (the rest follow: each bound
    // above is a box constraint).
    for (const double u : {0.0, 1.0}) {
        ControllerParams p = s.base_;
        if (auto why = setParameters(p, s.decode(std::vector<double>(s.dimension(), u))))
            return "the tuning box is not valid: " + *why;
    }
    return s;
}

std::vector<std::pair<std::string, double>> TuneSpace::decode(const std::vector<double>& u) const
{
    std::vector<std::pair<std::string, double>> out;
    auto value = [&](std::size_t v) {
        // pagmo's algorithms keep to the unit box (CMA-ES and xNES with force_bounds); the clamp
        // only guards the last bit of a rounding at its edges.
        const double t = std::clamp(u.at(v), 0.0, 1.0);
        return variables_[v].lo + t * (variables_[v].hi - variables_[v].lo);
    };
    for (std::size_t v = 0; v < variables_.size(); ++v) {
        if (static_cast<int>(v) == peaksAt_) {
            double p = value(v);
            out.emplace_back("p1", p);
            for (int j = 1; j < kFuzzySets; ++j) {
                p += value(v + static_cast<std::size_t>(j));
                out.emplace_back("p" + num(j + 1), p);
            }
            v += kFuzzySets - 1;
            continue;
        }
        out.emplace_back(variables_[v].name, value(v));
    }
    return out;
}

ControllerParams TuneSpace::apply(const std::vector<double>& u) const
{
    ControllerParams p = base_;
    // make() checked the box: every point of it is valid, so this cannot refuse.
    (void)setParameters(p, decode(u));
    return p;
}

std::optional<std::vector<double>> TuneSpace::encodeBase() const
{
    std::vector<double> u;
    auto unit = [&](std::size_t v, double x) {
        const TuneVariable& t = variables_[v];
        return (x - t.lo) / (t.hi - t.lo);
    };
    for (std::size_t v = 0; v < variables_.size(); ++v) {
        if (static_cast<int>(v) == peaksAt_) {
            const auto& pk = base_.fuzzy.peaks;
            u.push_back(unit(v, pk[0]));
            for (int j = 1; j < kFuzzySets; ++j) u.push_back(unit(v + static_cast<std::size_t>(j), pk[j] - pk[j - 1]));
            v += kFuzzySets - 1;
            continue;
        }
        u.push_back(unit(v, *getParameter(base_, variables_[v].name)));
    }
    for (const double x : u)
        if (!(x >= 0.0 && x <= 1.0)) return std::nullopt;
    return u;
}

std::pair<double, double> TuneSpace::parameterBounds(const std::string& name) const
{
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        if (parameters_[i] == name) return parameterBounds_[i];
    return {NAN, NAN};
}

}  // namespace hsmc::core
