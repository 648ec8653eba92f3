// SPDX-License-Identifier: MIT
#include "control/ConventionalSmc.h"

#include <cmath>

namespace hsmc::core {

ControlOutput ConventionalSmc::compute(const State& x, const Dynamics& fb) const
{
    ControlOutput out;
    SurfaceValues& v = out.surfaces;
    double s = 0.0, equivalent = 0.0, den = 0.0;
    for (int i = 0; i < p_.n; ++i) {
        const double a = p_.smc.a[i];
        v.alpha[i] = a;
        v.s[i] = p_.c[i] * x[2 * i] + x[2 * i + 1];
        s += a * v.s[i];
        v.layers[i] = s;
        equivalent -= a * (p_.c[i] * x[2 * i + 1] + fb.f[i]);
        den += a * fb.b[i];
    }
    v.Sn = s;
    out.eta = p_.smc.k;
    out.denominator = den;
    if (!(std::abs(den) >= p_.singularThreshold)) {
        out.singular = true;
        return out;
    }
    out.uEquivalent = equivalent / den;
    out.uSwitching = -p_.smc.k * sat(s / p_.smc.phi) / den;
    out.u = out.uEquivalent + out.uSwitching;
    return out;
}

}  // namespace hsmc::core
