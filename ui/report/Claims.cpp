// SPDX-License-Identifier: MIT
#include "Claims.h"

#include <cmath>

namespace hsmc::report {

namespace {

QString sec(double v)
{
    return std::isnan(v) ? QStringLiteral("n/a") : QString::number(v, 'f', 3) + " s";
}

// Four significant digits for the verdict text ("n/a" for NaN); files use io::num (round trip).
QString fourDigits(double v)
{
    return std::isnan(v) ? QStringLiteral("n/a") : QString::number(v, 'g', 4);
}

bool about(double value, double target)
{
    return std::isfinite(value) && std::abs(value - target) <= kAboutTolerance * target;
}

Outcome fromCount(int met, int of)
{
    if (met == of) return Outcome::Reproduced;
    return met > 0 ? Outcome::Partly : Outcome::NotReproduced;
}

// RMS(u, last s) of b as a fraction of a's (inf when a's is 0 and b's is not).
double ratio(double b, double a)
{
    if (a > 0.0) return b / a;
    return b > 0.0 ? INFINITY : 0.0;
}

}  // namespace

const char* outcomeText(Outcome o)
{
    switch (o) {
        case Outcome::Reproduced:
            return "REPRODUCED";
        case Outcome::Partly:
            return "PARTLY";
        case Outcome::NotReproduced:
            return "NOT REPRODUCED";
    }
    return "?";
}

std::vector<Verdict> judgeClaims(const SettingMetrics& m)
{
    std::vector<Verdict> out;
    const auto& pb = m.pendubot;
    const auto& dp = m.cartDoublePendulum;
    const QString tol = QString::number(kAboutTolerance * 100.0, 'f', 0) + " %";

    {  // C1
        Verdict v;
        v.id = "C1";
        v.claim = "Pendubot: the links converge in about 0.6 s and 1.5 s.";
        v.criterion = QString(
                          "settling time (last exit from 2 % of the peak |x|) within ±%1 of the stated time. "
                          "The sentence has two readings; the claim holds if either does: (a) link 1 (x1) ≈ 0.6 s "
                          "and link 2 (x3) ≈ 1.5 s under both HRSMC and HRFSMC k1 = 0.01; (b) the whole plant "
                          "settles in ≈ 0.6 s under HRSMC and ≈ 1.5 s under HRFSMC k1 = 0.01.")
                          .arg(tol);
        const bool a = about(pb.hrsmc.settlingTime[0], kPendubotLink1Time) &&
                       about(pb.hrsmc.settlingTime[2], kPendubotLink2Time) &&
                       about(pb.hrfsmcK1Small.settlingTime[0], kPendubotLink1Time) &&
                       about(pb.hrfsmcK1Small.settlingTime[2], kPendubotLink2Time);
        const bool b = about(pb.hrsmc.settlingTimeAll(), kPendubotLink1Time) &&
                       about(pb.hrfsmcK1Small.settlingTimeAll(), kPendubotLink2Time);
        v.evidence = QString(
                         "HRSMC: link 1 %1, link 2 %2; HRFSMC k1 = 0.01: link 1 %3, link 2 %4 "
                         "(reading a %5, reading b %6)")
                         .arg(sec(pb.hrsmc.settlingTime[0]), sec(pb.hrsmc.settlingTime[2]),
                              sec(pb.hrfsmcK1Small.settlingTime[0]), sec(pb.hrfsmcK1Small.settlingTime[2]),
                              a ? "met" : "not met", b ? "met" : "not met");
        v.outcome = (a || b) ? Outcome::Reproduced : Outcome::NotReproduced;
        out.push_back(v);
    }
    {  // C2
        Verdict v;
        v.id = "C2";
        v.claim = "HRSMC responds faster than HRFSMC with k1 = 0.01 (both plants).";
        v.criterion =
            "whole-plant settling time (largest over the positions) of HRSMC < that of HRFSMC k1 = 0.01, "
            "on each plant; PARTLY when it holds on one plant only.";
        const bool p = pb.hrsmc.settlingTimeAll() < pb.hrfsmcK1Small.settlingTimeAll();
        const bool d = dp.hrsmc.settlingTimeAll() < dp.hrfsmcK1Small.settlingTimeAll();
        v.evidence = QString("Pendubot %1 vs %2; cart double pendulum %3 vs %4")
                         .arg(sec(pb.hrsmc.settlingTimeAll()), sec(pb.hrfsmcK1Small.settlingTimeAll()),
                              sec(dp.hrsmc.settlingTimeAll()), sec(dp.hrfsmcK1Small.settlingTimeAll()));
        v.outcome = fromCount(int(p) + int(d), 2);
        out.push_back(v);
    }
    {  // C3
        Verdict v;
        v.id = "C3";
        v.claim = "With k1 = 0.01 the HRFSMC chattering \"completely disappears\" (both plants).";
        v.criterion = QString(
                          "RMS of u over the last second of HRFSMC k1 = 0.01 < %1 % of HRSMC's and its sign "
                          "changes of u over the last second < %2 % of HRSMC's (u no longer switches), on each "
                          "plant; PARTLY when it holds on one plant only.")
                          .arg(kChatteringGoneRatio * 100.0, 0, 'f', 0)
                          .arg(kSwitchingGoneRatio * 100.0, 0, 'f', 0);
        auto gone = [](const core::Metrics& fuzzy, const core::Metrics& plain, double& rms, double& switches) {
            rms = ratio(fuzzy.rmsULastSecond, plain.rmsULastSecond);
            switches = ratio(fuzzy.signChangesLastSecond, plain.signChangesLastSecond);
            return rms < kChatteringGoneRatio && switches < kSwitchingGoneRatio;
        };
        double rp = 0, sp = 0, rd = 0, sd = 0;
        const bool p = gone(pb.hrfsmcK1Small, pb.hrsmc, rp, sp);
        const bool d = gone(dp.hrfsmcK1Small, dp.hrsmc, rd, sd);
        v.evidence = QString(
                         "Pendubot RMS %1 vs %2 N·m (%3 %), sign changes %4 vs %5 (%6 %); cart double pendulum "
                         "RMS %7 vs %8 N (%9 %), sign changes %10 vs %11 (%12 %)")
                         .arg(fourDigits(pb.hrfsmcK1Small.rmsULastSecond), fourDigits(pb.hrsmc.rmsULastSecond),
                              QString::number(rp * 100.0, 'f', 1))
                         .arg(pb.hrfsmcK1Small.signChangesLastSecond)
                         .arg(pb.hrsmc.signChangesLastSecond)
                         .arg(sp * 100.0, 0, 'f', 1)
                         .arg(fourDigits(dp.hrfsmcK1Small.rmsULastSecond), fourDigits(dp.hrsmc.rmsULastSecond),
                              QString::number(rd * 100.0, 'f', 1))
                         .arg(dp.hrfsmcK1Small.signChangesLastSecond)
                         .arg(dp.hrsmc.signChangesLastSecond)
                         .arg(sd * 100.0, 0, 'f', 1);
        v.outcome = fromCount(int(p) + int(d), 2);
        out.push_back(v);
    }
    {  // C4
        Verdict v;
        v.id = "C4";
        v.claim = "With k1 = 5 HRFSMC is faster and chatters more (Pendubot, Figures 11–13).";
        v.criterion =
            "faster: whole-plant settling time of HRFSMC k1 = 5 < that of HRFSMC k1 = 0.01; chatters more: "
            "RMS of u over the last second of HRFSMC k1 = 5 > HRSMC's. PARTLY when only one part holds.";
        const bool faster = pb.hrfsmcK1Large.settlingTimeAll() < pb.hrfsmcK1Small.settlingTimeAll();
        const bool more = pb.hrfsmcK1Large.rmsULastSecond > pb.hrsmc.rmsULastSecond;
        v.evidence = QString("settling %1 (k1 = 5) vs %2 (k1 = 0.01); RMS u last second %3 (k1 = 5) vs %4 N·m (HRSMC)")
                         .arg(sec(pb.hrfsmcK1Large.settlingTimeAll()), sec(pb.hrfsmcK1Small.settlingTimeAll()),
                              fourDigits(pb.hrfsmcK1Large.rmsULastSecond), fourDigits(pb.hrsmc.rmsULastSecond));
        v.outcome = fromCount(int(faster) + int(more), 2);
        out.push_back(v);
    }
    {  // C5
        Verdict v;
        v.id = "C5";
        v.claim = "The cart double pendulum converges in about 3.5 s.";
        v.criterion = QString(
                          "whole-plant settling time (θ2 − θ1, θ1 and the cart) within 3.5 s ±%1 for HRSMC, HRFSMC "
                          "k1 = 0.01 and HRFSMC k1 = 5; PARTLY when it holds for some of them.")
                          .arg(tol);
        const double a = dp.hrsmc.settlingTimeAll(), b = dp.hrfsmcK1Small.settlingTimeAll(),
                     c = dp.hrfsmcK1Large.settlingTimeAll();
        v.evidence = QString("HRSMC %1, HRFSMC k1 = 0.01 %2, HRFSMC k1 = 5 %3").arg(sec(a), sec(b), sec(c));
        v.outcome = fromCount(int(about(a, kDoublePendulumTime)) + int(about(b, kDoublePendulumTime)) +
                                  int(about(c, kDoublePendulumTime)),
                              3);
        out.push_back(v);
    }
    return out;
}

}  // namespace hsmc::report
