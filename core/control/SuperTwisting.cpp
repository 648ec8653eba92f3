// SPDX-License-Identifier: MIT
#include "control/SuperTwisting.h"

#include <cmath>

namespace hsmc::core {

ControlOutput SuperTwisting::law(const State& x, const Dynamics& fb, double v) const
{
    ControlOutput out;
    out.surfaces = HierarchicalSurfaces::evaluate(p_, x);
    const auto& alpha = out.surfaces.alpha;
    const double Sn = out.surfaces.Sn;
    double equivalent = 0.0, den = 0.0;
    for (int i = 0; i < p_.n; ++i) {
        equivalent -= alpha[i] * (p_.c[i] * x[2 * i + 1] + fb.f[i]);
        den += alpha[i] * fb.b[i];
    }
    out.denominator = den;
    out.eta = p_.twisting.k1;
    if (!(std::abs(den) >= p_.singularThreshold)) {
        out.singular = true;
        return out;
    }
    out.uEquivalent = equivalent / den;
    out.uReaching = -p_.twisting.k1 * std::sqrt(std::abs(Sn)) * sgn(Sn) / den;
    out.uSwitching = -v / den;
    out.u = out.uEquivalent + out.uReaching + out.uSwitching;
    return out;
}

ControlOutput SuperTwisting::step(const State& x, const Dynamics& fb, ControllerMemory& memory, double ts) const
{
    ControlOutput out = law(x, fb, memory.v[0]);
    // A singular sample stops the run; the integral is left as it was.
    if (!out.singular) memory.v[0] += ts * p_.twisting.k2 * sgn(out.surfaces.Sn);
    return out;
}

}  // namespace hsmc::core
