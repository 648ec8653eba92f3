// SPDX-License-Identifier: MIT
#include "control/SlidingModeController.h"

#include "control/ControllerKind.h"
#include "control/ConventionalSmc.h"
#include "control/FuzzyGain.h"
#include "control/Hrfsmc.h"
#include "control/Hrsmc.h"
#include "control/Lqr.h"
#include "control/SuperTwisting.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hsmc::core {

SlidingModeController::SlidingModeController(const ControllerParams& p) : p_(p)
{
    if (auto why = validate(p)) throw std::invalid_argument(*why);
}

void SlidingModeController::setParams(const ControllerParams& p)
{
    if (auto why = validate(p)) throw std::invalid_argument(*why);
    p_ = p;
}

ControlOutput SlidingModeController::compute(const State& x, const Dynamics& fb) const
{
    ControlOutput out;
    out.surfaces = HierarchicalSurfaces::evaluate(p_, x);
    const auto& alpha = out.surfaces.alpha;
    const double Sn = out.surfaces.Sn;

    // Σ alpha_i b_i ueq_i written as −Σ alpha_i (c_i x_{2i} + f_i): no division by a b_i ≈ 0.
    double equivalent = 0.0, den = 0.0, D = 0.0;
    for (int i = 0; i < p_.n; ++i) {
        equivalent -= alpha[i] * (p_.c[i] * x[2 * i + 1] + fb.f[i]);
        den += alpha[i] * fb.b[i];
        D += std::abs(alpha[i]) * p_.dbar[i];
    }
    out.denominator = den;
    out.lumpedBound = D;
    out.eta = switchingGain(Sn);
    if (!(std::abs(den) >= p_.singularThreshold)) {
        out.singular = true;
        return out;
    }
    double m = 0.0;
    switch (p_.mismatch) {
        case MismatchTerm::Sgn:
            m = sgn(Sn);
            break;
        case MismatchTerm::Sat:
            m = sat(Sn / p_.sScale);
            break;
        case MismatchTerm::None:
            m = 0.0;
            break;
    }
    out.uEquivalent = equivalent / den;
    out.uReaching = -p_.k * Sn / den;
    out.uSwitching = -out.eta * sgn(Sn) / den;
    out.uMismatch = -D * m / den;
    out.u = out.uEquivalent + out.uReaching + out.uSwitching + out.uMismatch;
    return out;
}

double Hrfsmc::switchingGain(double Sn) const
{
    return FuzzyGain::eta(p_.fuzzy, p_.sScale, Sn);
}

std::unique_ptr<SlidingModeController> makeController(std::string_view id, const ControllerParams& p,
                                                      const Plant& plant)
{
    if (id == "hrsmc") return std::make_unique<Hrsmc>(p);
    if (id == "hrfsmc") return std::make_unique<Hrfsmc>(p);
    if (id == "lqr") return std::make_unique<Lqr>(p, plant);
    if (id == "smc") return std::make_unique<ConventionalSmc>(p);
    if (id == "super-twisting") return std::make_unique<SuperTwisting>(p);
    (void)controllerKind(id);  // throws, listing the known controllers
    throw std::invalid_argument("controller '" + std::string(id) + "' cannot run on a sliding-mode lane");
}

}  // namespace hsmc::core
