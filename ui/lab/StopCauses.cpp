// SPDX-License-Identifier: MIT
#include "StopCauses.h"

#include "control/HierarchicalSurfaces.h"
#include "sim/PaperCases.h"
#include "study/StudySpec.h"
#include "widgets/LaneLabels.h"

#include "io/TextFormat.h"

#include <cmath>
#include <limits>

namespace hsmc::ui {

namespace {
// Σ alpha_i b_i(0): the denominator of the equivalent control at the upright equilibrium.
double denominator(const core::Plant& plant, const core::ControllerParams& p)
{
    const core::Dynamics fb = plant.dynamics(core::State{});
    const core::SubVec a = core::HierarchicalSurfaces::alpha(p);
    double den = 0.0;
    for (int i = 0; i < p.n; ++i) den += a[i] * fb.b[i];
    return den;
}
QString number(double v)
{
    return QString::number(v, 'g', 4);
}
}  // namespace

int StopCauses::lane(const QString& message, const core::Scenario& s)
{
    int best = -1;
    qsizetype bestLength = 0;
    for (std::size_t l = 0; l < s.lanes.size() && l < 2; ++l) {
        const QString name = laneName(laneKind(s, l));
        const bool named = message.startsWith(name + QLatin1Char(':')) || message.startsWith(name + QLatin1Char(' '));
        if (named && name.size() > bestLength) {
            best = static_cast<int>(l);
            bestLength = name.size();
        }
    }
    return best;
}

double StopCauses::singularLambda1(const core::Plant& plant, const core::ControllerParams& p)
{
    return core::singularLambda1(plant, p);
}

QStringList StopCauses::causes(const core::Plant& plant, const core::ControllerParams& p,
                               const std::string& controllerId)
{
    QStringList out;
    const core::SubVec bounds = plant.slopeBounds();
    for (int i = 0; i < p.n; ++i) {
        const QString ci = QStringLiteral("c") + io::subscript(i + 1), ci0 = ci + io::subscript(0);
        if (!(p.c[i] > 0.0))
            out << QObject::tr("%1 = %2 is not positive (the surface does not converge)").arg(ci, number(p.c[i]));
        else if (p.c[i] >= bounds[i])
            out << QObject::tr("%1 = %2 is at or past its bound %3 = %4 (the stability condition)")
                       .arg(ci, number(p.c[i]), ci0, io::decimals(bounds[i], 2));
    }
    // The law divides by Σ alpha_i b_i: near zero, or with the sign flipped from the paper's
    // gains, the equivalent control is huge or pushes the wrong way.
    const double den = denominator(plant, p);
    double paperDen = 0.0;  // with the paper's layer weights (a plant without a paper case: none)
    for (const core::PaperCase& row : core::paperCases())
        if (row.plant == plant.id()) {
            core::ControllerParams q = p;
            q.lambda = row.lambda;
            paperDen = denominator(plant, q);
        }
    const bool flipped = den * paperDen < 0.0;
    const bool small = paperDen != 0.0 && std::abs(den) < 0.1 * std::abs(paperDen);
    if (flipped || small) {
        const double l1 = singularLambda1(plant, p);
        if (std::isfinite(l1))
            out << QObject::tr("λ₁ = %1 is %2 the law's singular value ≈ %3 (Σαᵢbᵢ = 0 there: Help ▸ The method)")
                       .arg(number(p.lambda[0]), flipped ? QObject::tr("past") : QObject::tr("near"),
                            QString::number(l1, 'f', 3));
        else
            out << QObject::tr("|Σαᵢbᵢ| = %1 is small: the law is close to singular").arg(number(std::abs(den)));
    }
    if (!(p.k > 0.0)) out << QObject::tr("k = %1 ≤ 0: no reaching term").arg(number(p.k));
    if (controllerId == "hrsmc" && !(p.eta > 0.0))
        out << QObject::tr("η = %1 ≤ 0: no switching term (no robustness)").arg(number(p.eta));
    return out;
}

}  // namespace hsmc::ui
