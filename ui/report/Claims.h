// SPDX-License-Identifier: MIT
#pragma once
// The paper's claims (its Section 5 and conclusion) and the numeric criteria by which one run is
// said to reproduce them. Pure functions of the metrics, so the verdicts can be tested on
// hand-made tables.
//
// State indices are controller coordinates (the help's conventions page): Pendubot x1 = q1 − π/2,
// link 1, x3 = q2, link 2; cart double pendulum x1 = θ2 − θ1, x3 = θ1, x5 = cart position.
#include "metrics/Metrics.h"

#include <QString>

#include <vector>

namespace hsmc::report {

/// The three runs of one plant under one setting; HRSMC is the same run in both pairs.
struct CaseMetrics {
    core::Metrics hrsmc;
    core::Metrics hrfsmcK1Small;  ///< HRFSMC, k1 = 0.01
    core::Metrics hrfsmcK1Large;  ///< HRFSMC, k1 = 5
};

struct SettingMetrics {
    CaseMetrics pendubot;
    CaseMetrics cartDoublePendulum;
};

enum class Outcome { Reproduced, Partly, NotReproduced };
[[nodiscard]] const char* outcomeText(Outcome o);  ///< "REPRODUCED", "PARTLY", "NOT REPRODUCED"

struct Verdict {
    QString id;         ///< "C1".."C5"
    QString claim;      ///< the paper's words
    QString criterion;  ///< the numeric test applied
    QString evidence;   ///< the numbers it was applied to
    Outcome outcome = Outcome::NotReproduced;
};

// Criteria, in one place so the report and the tests quote the same numbers.
inline constexpr double kAboutTolerance = 0.5;        ///< "about T s": settling time within T·(1 ± 0.5)
inline constexpr double kPendubotLink1Time = 0.6;     ///< s
inline constexpr double kPendubotLink2Time = 1.5;     ///< s
inline constexpr double kDoublePendulumTime = 3.5;    ///< s
inline constexpr double kChatteringGoneRatio = 0.05;  ///< RMS(u, last s) of HRFSMC < 5 % of HRSMC's
inline constexpr double kSwitchingGoneRatio = 0.25;   ///< and its sign changes (last s) < 25 % of HRSMC's

/// One verdict per claim, in the order C1..C5.
[[nodiscard]] std::vector<Verdict> judgeClaims(const SettingMetrics& m);

}  // namespace hsmc::report
