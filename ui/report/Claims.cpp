// SPDX-License-Identifier: MIT
#include "Claims.h"

#include <algorithm>
#include <cmath>

namespace hsmc::report {

namespace {

using T = ClaimTest;
using M = ClaimMeasure;
using L = ClaimLane;

QString fourDigits(double v)
{
    return std::isnan(v) ? QStringLiteral("n/a") : QString::number(v, 'g', 4);
}

QString pct(double v)
{
    return QString::number(v * 100.0, 'f', 0) + " %";
}

// b as a fraction of a (inf when a is 0 and b is not).
double ratio(double b, double a)
{
    if (a > 0.0) return b / a;
    return b > 0.0 ? INFINITY : 0.0;
}

const core::Metrics& laneOf(const CaseMetrics& c, ClaimLane l)
{
    switch (l) {
        case L::Hrsmc:
            return c.hrsmc;
        case L::K1Small:
            return c.hrfsmcK1Small;
        case L::K1Large:
            break;
    }
    return c.hrfsmcK1Large;
}

QString laneName(ClaimLane l)
{
    switch (l) {
        case L::Hrsmc:
            return QStringLiteral("HRSMC");
        case L::K1Small:
            return QStringLiteral("HRFSMC k1 = 0.01");
        case L::K1Large:
            break;
    }
    return QStringLiteral("HRFSMC k1 = 5");
}

QString stateName(bool pendubot, int j)
{
    if (pendubot) return j == 0 ? QStringLiteral("link 1") : QStringLiteral("link 2");
    switch (j) {
        case 0:
            return QStringLiteral("θ2 − θ1");
        case 2:
            return QStringLiteral("pendulum 1");
        default:
            return QStringLiteral("cart");
    }
}

double overshoot(const core::Metrics& m)
{
    double worst = 0.0;
    for (int j = 0; j < m.states; j += 2) worst = std::max(worst, m.overshoot[static_cast<std::size_t>(j)]);
    return worst;
}

bool shorter(double a, double b)  // a settled, and sooner than b (or b never did)
{
    return std::isfinite(a) && (!std::isfinite(b) || a < b);
}

Outcome fromCount(std::size_t met, std::size_t of)
{
    if (of > 0 && met == of) return Outcome::Reproduced;
    return met > 0 ? Outcome::Partly : Outcome::NotReproduced;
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

const char* outcomeKey(Outcome o)
{
    switch (o) {
        case Outcome::Reproduced:
            return "reproduced";
        case Outcome::Partly:
            return "partly";
        case Outcome::NotReproduced:
            return "not reproduced";
    }
    return "?";
}

QString verdictText(Outcome o, bool fasterThanPaper)
{
    if (o == Outcome::Partly && fasterThanPaper) return QStringLiteral("partly (faster than the paper)");
    return QString::fromLatin1(outcomeKey(o));
}

QString criterionText(const ClaimSpec& c)
{
    const QString subject = laneName(c.subject);
    const QString where = c.plants == kBothPlants ? QStringLiteral(" on each plant") : QString();
    const QString each = c.measure == M::States ? QStringLiteral(" for each state named") : QString();
    const bool several = c.plants == kBothPlants || std::max(c.pendubotStates.size(), c.cartStates.size()) > 1;
    const QString some =
        several ? QStringLiteral("; partly when that holds for some of them only.") : QStringLiteral(".");
    switch (c.test) {
        case T::About:
            return QString(
                       "%7 within %1 s ± %2 (%3–%4 s) for %5%6: "
                       "reproduced; none slower and some faster than that: partly (faster than the paper); any "
                       "slower or never settled: not reproduced.")
                .arg(c.seconds)
                .arg(pct(kAboutTolerance))
                .arg(c.seconds * (1.0 - kAboutTolerance), 0, 'g', 4)
                .arg(c.seconds * (1.0 + kAboutTolerance), 0, 'g', 4)
                .arg(c.alsoHrsmc ? "HRSMC and " + subject : subject)
                .arg(c.measure == M::Settling ? QStringLiteral(", each link named") : QString())
                .arg(c.measure == M::Settling
                         ? QStringLiteral("settling time (the last exit from 2 % of the peak |x|)")
                         : QStringLiteral("whole-plant settling time (the latest of the positions' last exits from "
                                          "2 % of their peak |x|)"));
        case T::Gone:
            return QString(
                       "%1's RMS over the last second below %2 of HRSMC's and its sign changes there below %3 of "
                       "HRSMC's%4%5%6")
                .arg(subject, pct(kChatteringGoneRatio), pct(kSwitchingGoneRatio), each, where, some);
        case T::Greater:
        case T::Smaller:
            return QString("%1's %2 %3 × HRSMC's%4%5%6")
                .arg(subject,
                     c.measure == M::Overshoot ? QStringLiteral("largest overshoot of a position state")
                                               : QStringLiteral("RMS over the last second"),
                     c.test == T::Greater ? "above " + QString::number(1.0 + kMoreMargin, 'f', 2)
                                          : "below " + QString::number(1.0 - kMoreMargin, 'f', 2),
                     each, where, some);
        case T::Faster:
            return QString("%1's whole-plant settling time shorter than HRSMC's%2.").arg(subject, where) +
                   (c.plants == kBothPlants ? QStringLiteral(" Partly when on one plant only.") : QString());
        case T::Slower:
            return QString("HRSMC's whole-plant settling time shorter than %1's%2.").arg(subject, where) +
                   (c.plants == kBothPlants ? QStringLiteral(" Partly when on one plant only.") : QString());
        case T::Equally:
            return QString("%1's whole-plant settling time within ±%2 of HRSMC's.").arg(subject, pct(kEqualMargin));
    }
    return {};
}

Verdict judgeClaim(const ClaimSpec& c, const SettingMetrics& m)
{
    Verdict v;
    v.id = QString::fromLatin1(c.id);
    for (const bool pendubot : {true, false}) {
        if (!(c.plants & (pendubot ? kPendubot : kCart))) continue;
        const CaseMetrics& cm = pendubot ? m.pendubot : m.cartDoublePendulum;
        const QString plant = pendubot ? QStringLiteral("Pendubot") : QStringLiteral("cart double pendulum");
        const auto& states = pendubot ? c.pendubotStates : c.cartStates;
        const core::Metrics& s = laneOf(cm, c.subject);
        const core::Metrics& h = cm.hrsmc;
        switch (c.test) {
            case T::About: {
                std::vector<ClaimLane> lanes;
                if (c.alsoHrsmc) lanes.push_back(L::Hrsmc);
                lanes.push_back(c.subject);
                for (const ClaimLane l : lanes) {
                    const core::Metrics& x = laneOf(cm, l);
                    std::vector<std::pair<QString, double>> values;
                    if (c.measure == M::Settling)
                        for (const int j : states)
                            values.push_back({stateName(pendubot, j), x.settlingTime[static_cast<std::size_t>(j)]});
                    else
                        values.push_back({QStringLiteral("whole plant"), x.settlingTimeAll()});
                    for (const auto& [name, t] : values) {
                        ClaimCheck k;
                        k.label = QString("%1 %2, %3 settling time [s]").arg(plant, name, laneName(l));
                        k.value = t;
                        k.against = c.seconds;
                        // The band's ends belong to it (1e-9 s: rounding, far below one sample).
                        k.met = std::isfinite(t) && std::abs(t - c.seconds) <= kAboutTolerance * c.seconds + 1e-9;
                        k.early = std::isfinite(t) && t < c.seconds * (1.0 - kAboutTolerance) - 1e-9;
                        v.checks.push_back(k);
                    }
                }
                break;
            }
            case T::Gone:
            case T::Greater:
            case T::Smaller: {
                struct Q {
                    QString name;
                    double a, b, a2, b2;
                };
                std::vector<Q> qs;
                if (c.measure == M::U)
                    qs.push_back({QStringLiteral("u"), s.rmsULastSecond, h.rmsULastSecond,
                                  double(s.signChangesLastSecond), double(h.signChangesLastSecond)});
                else if (c.measure == M::Overshoot)
                    qs.push_back({QStringLiteral("largest overshoot"), overshoot(s), overshoot(h), 0, 0});
                else
                    for (const int j : states) {
                        const auto i = static_cast<std::size_t>(j);
                        qs.push_back({stateName(pendubot, j), s.rmsXLastSecond[i], h.rmsXLastSecond[i],
                                      double(s.signChangesXLastSecond[i]), double(h.signChangesXLastSecond[i])});
                    }
                for (const Q& q : qs) {
                    ClaimCheck k;
                    const bool rms = c.measure != M::Overshoot;
                    k.label = QString("%1 %2, %3 vs HRSMC%4")
                                  .arg(plant, q.name, laneName(c.subject),
                                       rms ? QStringLiteral(" (RMS over the last second)") : QString());
                    k.value = q.a;
                    k.against = q.b;
                    k.value2 = q.a2;
                    k.against2 = q.b2;
                    const double r = ratio(q.a, q.b);
                    if (c.test == T::Gone)
                        k.met = r < kChatteringGoneRatio && ratio(q.a2, q.b2) < kSwitchingGoneRatio;
                    else if (c.test == T::Greater)
                        k.met = r > 1.0 + kMoreMargin;
                    else
                        k.met = r < 1.0 - kMoreMargin;
                    v.checks.push_back(k);
                }
                break;
            }
            case T::Faster:
            case T::Slower:
            case T::Equally: {
                ClaimCheck k;
                k.label = QString("%1 whole-plant settling time [s], %2 vs HRSMC").arg(plant, laneName(c.subject));
                k.value = s.settlingTimeAll();
                k.against = h.settlingTimeAll();
                if (c.test == T::Faster)
                    k.met = shorter(k.value, k.against);
                else if (c.test == T::Slower)
                    k.met = shorter(k.against, k.value);
                else
                    k.met = std::isfinite(k.value) && std::isfinite(k.against) &&
                            std::abs(k.value - k.against) <= kEqualMargin * k.against;
                v.checks.push_back(k);
                break;
            }
        }
    }
    const auto met =
        static_cast<std::size_t>(std::count_if(v.checks.begin(), v.checks.end(), [](auto& k) { return k.met; }));
    if (c.test == T::About) {
        const bool late = std::any_of(v.checks.begin(), v.checks.end(), [](auto& k) { return !k.met && !k.early; });
        const bool early = std::any_of(v.checks.begin(), v.checks.end(), [](auto& k) { return k.early; });
        v.outcome = met == v.checks.size() ? Outcome::Reproduced
                    : (!late && early)     ? Outcome::Partly
                                           : Outcome::NotReproduced;
        v.fasterThanPaper = v.outcome == Outcome::Partly;
    } else {
        v.outcome = fromCount(met, v.checks.size());
    }
    QStringList parts;
    for (const ClaimCheck& k : v.checks) {
        QString t = QString("%1: %2 vs %3").arg(k.label, fourDigits(k.value), fourDigits(k.against));
        if (c.test == T::Gone)
            t += QString(" (%1 %), sign changes %2 vs %3")
                     .arg(ratio(k.value, k.against) * 100.0, 0, 'f', 1)
                     .arg(k.value2)
                     .arg(k.against2);
        parts << t + (k.met ? QStringLiteral(" — met") : QStringLiteral(" — not met"));
    }
    v.evidence = parts.join(QStringLiteral("; "));
    return v;
}

std::vector<Verdict> judgeClaims(const SettingMetrics& m)
{
    std::vector<Verdict> out;
    for (const ClaimSpec& c : claimTable()) out.push_back(judgeClaim(c, m));
    return out;
}

SeededVerdict combineSeeds(const std::vector<std::uint64_t>& seeds, std::vector<Verdict> perSeed)
{
    SeededVerdict s;
    s.seeds = seeds;
    s.perSeed = std::move(perSeed);
    if (s.perSeed.empty()) return s;
    const Verdict& first = s.perSeed.front();
    s.seedsAgree = std::all_of(s.perSeed.begin(), s.perSeed.end(), [&](const Verdict& v) {
        return v.outcome == first.outcome && v.fasterThanPaper == first.fasterThanPaper;
    });
    if (s.seedsAgree) {
        s.outcome = first.outcome;
        s.fasterThanPaper = first.fasterThanPaper;
        return s;
    }
    // The seeds differ: it holds on some of them at most, so partly — faster than the paper when
    // every seed that missed it did so by being early.
    s.outcome = Outcome::Partly;
    s.fasterThanPaper = std::all_of(s.perSeed.begin(), s.perSeed.end(), [](const Verdict& v) {
        return v.outcome == Outcome::Reproduced || v.fasterThanPaper;
    });
    return s;
}

QString SeededVerdict::text() const
{
    QString t = verdictText(outcome, fasterThanPaper);
    if (seedsAgree) return t;
    QStringList each;
    for (std::size_t i = 0; i < perSeed.size() && i < seeds.size(); ++i)
        each << QString("seed %1 %2").arg(seeds[i]).arg(verdictText(perSeed[i].outcome, perSeed[i].fasterThanPaper));
    return t + " — differs between seeds: " + each.join(QStringLiteral(", "));
}

}  // namespace hsmc::report
