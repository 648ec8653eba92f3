// SPDX-License-Identifier: MIT
#include "control/ControllerParams.h"

#include <charconv>
#include <cmath>
#include "model/Format.h"

namespace hsmc::core {

std::string_view toString(MismatchTerm m)
{
    switch (m) {
        case MismatchTerm::Sgn:
            return "sgn";
        case MismatchTerm::Sat:
            return "sat";
        case MismatchTerm::None:
            return "none";
    }
    return "sgn";
}

std::optional<MismatchTerm> mismatchFromString(std::string_view s)
{
    if (s == "sgn") return MismatchTerm::Sgn;
    if (s == "sat") return MismatchTerm::Sat;
    if (s == "none") return MismatchTerm::None;
    return std::nullopt;
}

std::optional<std::string> validate(const ControllerParams& p)
{
    if (p.n < 1 || p.n > kMaxSubsystems) return "the controller supports 1 to " + num(kMaxSubsystems) + " subsystems";
    auto finite = [](double v) { return std::isfinite(v); };
    for (int i = 0; i < p.n; ++i) {
        if (!finite(p.c[i]) || p.c[i] <= 0.0) return "c" + num(i + 1) + " must be a finite number > 0";
        if (!finite(p.dbar[i]) || p.dbar[i] < 0.0) return "dbar" + num(i + 1) + " must be a finite number ≥ 0";
    }
    for (int i = 0; i + 1 < p.n; ++i)
        if (!finite(p.lambda[i]) || p.lambda[i] == 0.0)
            return "lambda" + num(i + 1) + " must be a finite, non-zero number";
    if (!finite(p.k) || p.k < 0.0) return std::string("k must be a finite number ≥ 0");
    if (!finite(p.eta) || p.eta < 0.0) return std::string("eta must be a finite number ≥ 0");
    if (!finite(p.sScale) || p.sScale <= 0.0) return std::string("s_scale must be a finite number > 0");
    if (!finite(p.fuzzy.k1) || p.fuzzy.k1 <= 0.0) return std::string("k1 must be a finite number > 0");
    for (int j = 0; j < kFuzzySets; ++j) {
        if (!finite(p.fuzzy.peaks[j])) return "fuzzy peak p" + num(j + 1) + " must be finite";
        if (!finite(p.fuzzy.centres[j]) || p.fuzzy.centres[j] < 0.0)
            return "fuzzy centre y" + num(j + 1) + " must be a finite number ≥ 0 (eta(S_n) must not be negative)";
        if (j > 0 && !(p.fuzzy.peaks[j] > p.fuzzy.peaks[j - 1]))
            return "fuzzy peaks must increase: p" + num(j + 1) + " = " + num(p.fuzzy.peaks[j]) + " is not above p" +
                   num(j) + " = " + num(p.fuzzy.peaks[j - 1]);
    }
    if (!finite(p.singularThreshold) || p.singularThreshold <= 0.0)
        return std::string("the singularity threshold must be > 0");
    // The baselines: LQR needs Q ≥ 0 and R > 0 for its cost to be a cost; SMC's a_1 is the
    // normalisation (not a parameter), a zero a_i would drop subsystem i from the surface.
    for (int j = 0; j < 2 * p.n; ++j)
        if (!finite(p.lqr.q[j]) || p.lqr.q[j] < 0.0)
            return "lqr_q" + num(j + 1) + " (LQR state weight) must be a finite number ≥ 0";
    if (!finite(p.lqr.r) || p.lqr.r <= 0.0) return std::string("lqr_r (LQR input weight) must be a finite number > 0");
    if (p.smc.a[0] != 1.0) return std::string("the SMC surface weight a1 is fixed at 1");
    for (int i = 1; i < p.n; ++i)
        if (!finite(p.smc.a[i]) || p.smc.a[i] == 0.0)
            return "smc_a" + num(i + 1) + " (SMC surface weight) must be a finite, non-zero number";
    if (!finite(p.smc.k) || p.smc.k < 0.0) return std::string("smc_k (SMC switching gain) must be a finite number ≥ 0");
    if (!finite(p.smc.phi) || p.smc.phi <= 0.0)
        return std::string("smc_phi (SMC boundary-layer width) must be a finite number > 0");
    if (!finite(p.twisting.k1) || p.twisting.k1 < 0.0)
        return std::string("st_k1 (super-twisting proportional gain) must be a finite number ≥ 0");
    if (!finite(p.twisting.k2) || p.twisting.k2 < 0.0)
        return std::string("st_k2 (super-twisting integral gain) must be a finite number ≥ 0");
    return std::nullopt;
}

namespace {
// Splits "lambda12" into {"lambda", 12}; index 0 when there is no trailing number.
std::pair<std::string_view, int> splitIndex(std::string_view name)
{
    std::size_t pos = name.size();
    while (pos > 0 && name[pos - 1] >= '0' && name[pos - 1] <= '9') --pos;
    int index = 0;
    if (pos < name.size()) {
        auto [ptr, ec] = std::from_chars(name.data() + pos, name.data() + name.size(), index);
        if (ec != std::errc{} || ptr != name.data() + name.size()) return {name, -1};
    }
    return {name.substr(0, pos), index};
}

// The storage a name refers to, or nullptr.
double* slot(ControllerParams& p, std::string_view name)
{
    if (name == "k") return &p.k;
    if (name == "eta") return &p.eta;
    if (name == "k1") return &p.fuzzy.k1;
    if (name == "s_scale") return &p.sScale;
    if (name == "lqr_r") return &p.lqr.r;
    if (name == "smc_k") return &p.smc.k;
    if (name == "smc_phi") return &p.smc.phi;
    if (name == "st_k1") return &p.twisting.k1;
    if (name == "st_k2") return &p.twisting.k2;
    auto [stem, idx] = splitIndex(name);
    if (idx < 1) return nullptr;
    const int i = idx - 1;
    if (stem == "c" && i < p.n) return &p.c[i];
    if (stem == "dbar" && i < p.n) return &p.dbar[i];
    if (stem == "lambda" && i < p.n - 1) return &p.lambda[i];
    if (stem == "p" && i < kFuzzySets) return &p.fuzzy.peaks[i];
    if (stem == "y" && i < kFuzzySets) return &p.fuzzy.centres[i];
    if (stem == "lqr_q" && i < 2 * p.n) return &p.lqr.q[i];
    if (stem == "smc_a" && i >= 1 && i < p.n) return &p.smc.a[i];  // a1 = 1 is not a parameter
    return nullptr;
}
}  // namespace

std::vector<std::string> parameterNames(int n)
{
    std::vector<std::string> names;
    for (int i = 1; i <= n; ++i) names.push_back("c" + num(i));
    for (int i = 1; i < n; ++i) names.push_back("lambda" + num(i));
    names.emplace_back("k");
    names.emplace_back("eta");
    for (int i = 1; i <= n; ++i) names.push_back("dbar" + num(i));
    names.emplace_back("k1");
    names.emplace_back("s_scale");
    for (int j = 1; j <= kFuzzySets; ++j) names.push_back("p" + num(j));
    for (int j = 1; j <= kFuzzySets; ++j) names.push_back("y" + num(j));
    for (int j = 1; j <= 2 * n; ++j) names.push_back("lqr_q" + num(j));
    names.emplace_back("lqr_r");
    for (int i = 2; i <= n; ++i) names.push_back("smc_a" + num(i));
    names.emplace_back("smc_k");
    names.emplace_back("smc_phi");
    names.emplace_back("st_k1");
    names.emplace_back("st_k2");
    return names;
}

bool controllerReads(std::string_view controllerId, std::string_view name)
{
    const bool fuzzy = name == "k1" || name == "s_scale" ||
                       (name.size() == 2 && (name[0] == 'p' || name[0] == 'y') && name[1] >= '1' && name[1] <= '9');
    const bool lqr = name.starts_with("lqr_");
    const bool smc = name.starts_with("smc_");
    const bool twisting = name.starts_with("st_");
    const bool baseline = lqr || smc || twisting;
    const auto [stem, index] = splitIndex(name);
    const bool slope = stem == "c" && index >= 1;
    const bool layer = stem == "lambda" && index >= 1;
    if (controllerId == "hrsmc") return !fuzzy && !baseline;
    if (controllerId == "hrfsmc") return name != "eta" && !baseline;
    if (controllerId == "lqr") return lqr;
    if (controllerId == "smc") return smc || slope;
    if (controllerId == "super-twisting") return twisting || slope || layer;
    return true;
}

std::optional<double> getParameter(const ControllerParams& p, std::string_view name)
{
    double* s = slot(const_cast<ControllerParams&>(p), name);
    if (!s) return std::nullopt;
    return *s;
}

std::optional<std::string> setParameter(ControllerParams& p, std::string_view name, double value)
{
    return setParameters(p, {{std::string(name), value}});
}

std::optional<std::string> setParameters(ControllerParams& p, const std::vector<std::pair<std::string, double>>& values)
{
    ControllerParams candidate = p;
    for (const auto& [name, value] : values) {
        double* s = slot(candidate, name);
        if (!s) return "unknown controller parameter '" + name + "'";
        *s = value;
    }
    if (auto why = validate(candidate)) return why;
    p = candidate;
    return std::nullopt;
}

}  // namespace hsmc::core
