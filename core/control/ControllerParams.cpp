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
    auto [stem, idx] = splitIndex(name);
    if (idx < 1) return nullptr;
    const int i = idx - 1;
    if (stem == "c" && i < p.n) return &p.c[i];
    if (stem == "dbar" && i < p.n) return &p.dbar[i];
    if (stem == "lambda" && i < p.n - 1) return &p.lambda[i];
    if (stem == "p" && i < kFuzzySets) return &p.fuzzy.peaks[i];
    if (stem == "y" && i < kFuzzySets) return &p.fuzzy.centres[i];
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
    return names;
}

bool controllerReads(std::string_view controllerId, std::string_view name)
{
    const bool fuzzy = name == "k1" || name == "s_scale" ||
                       (name.size() == 2 && (name[0] == 'p' || name[0] == 'y') && name[1] >= '1' && name[1] <= '9');
    if (controllerId == "hrsmc") return !fuzzy;
    if (controllerId == "hrfsmc") return name != "eta";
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
