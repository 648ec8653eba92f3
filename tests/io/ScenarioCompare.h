// SPDX-License-Identifier: MIT
#pragma once
// Bit-exact comparison of scenarios for the io tests: the first differing field, by name, so a
// failed round trip says what was lost. Doubles compare by their bits (−0 ≠ +0), which is
// stricter than == and is what "the file gives back the same run" needs.
#include "sim/Scenario.h"

#include <QString>

#include <bit>
#include <cstdint>

namespace hsmc::test {

inline bool sameBits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Empty when a and b are identical in every field; else "field: a vs b".
inline QString firstDifference(const core::Scenario& a, const core::Scenario& b)
{
    auto d = [](const QString& name, double x, double y) {
        return sameBits(x, y) ? QString()
                              : QStringLiteral("%1: %2 vs %3").arg(name).arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
    };
    QString why;
    auto check = [&](const QString& name, double x, double y) {
        if (why.isEmpty()) why = d(name, x, y);
    };
    if (a.plant != b.plant) return QStringLiteral("plant");
    if (a.plantParams.size() != b.plantParams.size()) return QStringLiteral("plantParams size");
    for (auto ia = a.plantParams.begin(), ib = b.plantParams.begin(); ia != a.plantParams.end(); ++ia, ++ib) {
        if (ia->first != ib->first) return QStringLiteral("plantParams key ") + QString::fromStdString(ia->first);
        check(QStringLiteral("plantParams.") + QString::fromStdString(ia->first), ia->second, ib->second);
    }
    for (int j = 0; j < core::kMaxStates; ++j) check(QStringLiteral("x0[%1]").arg(j), a.x0[j], b.x0[j]);
    check(QStringLiteral("duration"), a.duration, b.duration);
    if (a.lanes.size() != b.lanes.size()) return QStringLiteral("lanes size");
    for (std::size_t i = 0; i < a.lanes.size(); ++i)
        if (a.lanes[i].controller != b.lanes[i].controller) return QStringLiteral("lanes[%1].controller").arg(i);
    for (std::size_t lane = 0; lane < a.lanes.size(); ++lane) {
        const QString name = QStringLiteral("lanes[%1]").arg(lane);
        const core::ControllerParams* pa = &a.lanes[lane].params;
        const core::ControllerParams* pb = &b.lanes[lane].params;
        if (!why.isEmpty()) break;
        if (pa->n != pb->n) return name + QStringLiteral(".n");
        if (pa->mismatch != pb->mismatch) return name + QStringLiteral(".mismatch");
        for (int i = 0; i < core::kMaxSubsystems; ++i) {
            check(name + QStringLiteral(".c[%1]").arg(i), pa->c[i], pb->c[i]);
            check(name + QStringLiteral(".dbar[%1]").arg(i), pa->dbar[i], pb->dbar[i]);
        }
        for (int i = 0; i + 1 < core::kMaxSubsystems; ++i)
            check(name + QStringLiteral(".lambda[%1]").arg(i), pa->lambda[i], pb->lambda[i]);
        check(name + QStringLiteral(".k"), pa->k, pb->k);
        check(name + QStringLiteral(".eta"), pa->eta, pb->eta);
        check(name + QStringLiteral(".sScale"), pa->sScale, pb->sScale);
        check(name + QStringLiteral(".singularThreshold"), pa->singularThreshold, pb->singularThreshold);
        check(name + QStringLiteral(".k1"), pa->fuzzy.k1, pb->fuzzy.k1);
        for (int j = 0; j < core::kFuzzySets; ++j) {
            check(name + QStringLiteral(".peaks[%1]").arg(j), pa->fuzzy.peaks[j], pb->fuzzy.peaks[j]);
            check(name + QStringLiteral(".centres[%1]").arg(j), pa->fuzzy.centres[j], pb->fuzzy.centres[j]);
        }
        // The baselines' gains.
        for (int j = 0; j < core::kMaxStates; ++j)
            check(name + QStringLiteral(".lqr.q[%1]").arg(j), pa->lqr.q[j], pb->lqr.q[j]);
        check(name + QStringLiteral(".lqr.r"), pa->lqr.r, pb->lqr.r);
        for (int i = 0; i < core::kMaxSubsystems; ++i)
            check(name + QStringLiteral(".smc.a[%1]").arg(i), pa->smc.a[i], pb->smc.a[i]);
        check(name + QStringLiteral(".smc.k"), pa->smc.k, pb->smc.k);
        check(name + QStringLiteral(".smc.phi"), pa->smc.phi, pb->smc.phi);
        check(name + QStringLiteral(".twisting.k1"), pa->twisting.k1, pb->twisting.k1);
        check(name + QStringLiteral(".twisting.k2"), pa->twisting.k2, pb->twisting.k2);
    }
    if (!why.isEmpty()) return why;
    const auto &sa = a.sim, &sb = b.sim;
    check(QStringLiteral("sim.ts"), sa.ts, sb.ts);
    check(QStringLiteral("sim.absTol"), sa.absTol, sb.absTol);
    check(QStringLiteral("sim.relTol"), sa.relTol, sb.relTol);
    check(QStringLiteral("sim.amplitude"), sa.amplitude, sb.amplitude);
    check(QStringLiteral("sim.divergenceLimit"), sa.divergenceLimit, sb.divergenceLimit);
    if (!why.isEmpty()) return why;
    if (sa.substeps != sb.substeps) return QStringLiteral("sim.substeps");
    if (sa.integrator != sb.integrator) return QStringLiteral("sim.integrator");
    if (sa.disturbance != sb.disturbance) return QStringLiteral("sim.disturbance");
    if (sa.seed != sb.seed) return QStringLiteral("sim.seed: %1 vs %2").arg(sa.seed).arg(sb.seed);
    if (!(a.truePlant == b.truePlant)) return QStringLiteral("truePlant");
    return {};
}

}  // namespace hsmc::test
