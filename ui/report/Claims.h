// SPDX-License-Identifier: MIT
#pragma once
// The paper's claims (its Section 5 and conclusion), each an entry of one table (claimTable()):
// the sentence it comes from, the figures, the quantity measured, the comparator the sentence
// names and the test applied to it. Judging is a pure function of the metrics, so every
// criterion can be tested on hand-made tables.
//
// State indices are controller coordinates (the help's conventions page): Pendubot x1 = q1 − π/2,
// link 1, x3 = q2, link 2; cart double pendulum x1 = θ2 − θ1, x3 = θ1 (pendulum 1), x5 = cart.
#include "metrics/Metrics.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <span>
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
[[nodiscard]] const char* outcomeKey(Outcome o);   ///< "reproduced", "partly", "not reproduced"

// Criteria, in one place so the report, the tests and claims.json quote the same numbers.
inline constexpr double kAboutTolerance = 0.25;       ///< "about T s": settling time within T·(1 ± 0.25)
inline constexpr double kChatteringGoneRatio = 0.05;  ///< "completely gone": RMS (last s) < 5 % of the comparator's
inline constexpr double kSwitchingGoneRatio = 0.25;   ///< and sign changes (last s) < 25 % of the comparator's
inline constexpr double kMoreMargin = 0.10;           ///< "greater": > 1.10 ×, "smaller": < 0.90 × the comparator's
inline constexpr double kEqualMargin = 0.10;          ///< "equally": settling times within ±10 % of the comparator's

enum class ClaimTest {
    About,    ///< settling time(s) about `seconds`
    Gone,     ///< RMS and sign changes over the last second far below the comparator's
    Greater,  ///< RMS over the last second (or overshoot) > (1 + kMoreMargin) × the comparator's
    Smaller,  ///< … < (1 − kMoreMargin) × the comparator's
    Faster,   ///< settling time shorter than the comparator's
    Slower,   ///< settling time longer than the comparator's
    Equally,  ///< settling times within ±kEqualMargin of each other
};
enum class ClaimLane { Hrsmc, K1Small, K1Large };
enum class ClaimMeasure {
    Settling,       ///< settling time of each named state
    WholeSettling,  ///< the largest position settling time (when the whole plant has settled)
    U,              ///< u over the last second
    States,         ///< each named state over the last second
    Overshoot,      ///< the largest overshoot of a position state (the transient)
};
enum ClaimPlants : unsigned { kPendubot = 1u, kCart = 2u, kBothPlants = 3u };

/// One claim of the paper, as data.
struct ClaimSpec {
    const char* id;          ///< "P1" … "P9", "G1" … "G6", "D1" … "D8", "C1"
    const char* where;       ///< "Section 5.1, k1 = 0.01"
    const char* sentence;    ///< the paper's words, quoted
    const char* figures;     ///< "Figures 7, 8"
    const char* quantity;    ///< what is measured, for people
    const char* comparator;  ///< "hrsmc", or "paper: 0.6 s" for an "about" claim
    ClaimTest test;
    ClaimMeasure measure;
    unsigned plants;                       ///< ClaimPlants
    ClaimLane subject;                     ///< the HRFSMC case the sentence is about
    std::vector<int> pendubotStates = {};  ///< Settling / States: which states on the Pendubot
    std::vector<int> cartStates = {};      ///< … on the cart double pendulum
    double seconds = 0.0;                  ///< About: the paper's time
    bool alsoHrsmc = false;                ///< About: HRSMC must converge in that time too
};

/// The 24 claims, in the paper's order.
[[nodiscard]] std::span<const ClaimSpec> claimTable();
/// The criterion of a claim, in words, with the numbers of the constants above.
[[nodiscard]] QString criterionText(const ClaimSpec& c);

/// One number compared: the subject's value and what it was compared with (a comparator's value
/// or the paper's time).
struct ClaimCheck {
    QString label;          ///< "Pendubot link 1, HRSMC settling time [s]"
    double value = 0.0;     ///< the subject's
    double against = 0.0;   ///< the comparator's (or the paper's time)
    double value2 = 0.0;    ///< Gone: the subject's sign changes
    double against2 = 0.0;  ///< Gone: the comparator's sign changes
    bool met = false;
    bool early = false;  ///< About: faster than the paper (below its band)
};

/// One claim judged on one table.
struct Verdict {
    QString id;
    Outcome outcome = Outcome::NotReproduced;
    bool fasterThanPaper = false;  ///< About, PARTLY: every miss was early
    std::vector<ClaimCheck> checks;
    QString evidence;  ///< the numbers, for people
};

/// Every claim of claimTable() on one table, in its order.
[[nodiscard]] std::vector<Verdict> judgeClaims(const SettingMetrics& m);
/// One claim.
[[nodiscard]] Verdict judgeClaim(const ClaimSpec& c, const SettingMetrics& m);

/// A verdict in words: "reproduced", "partly (faster than the paper)", "not reproduced".
[[nodiscard]] QString verdictText(Outcome o, bool fasterThanPaper);

/// One claim judged on several seeds.
struct SeededVerdict {
    std::vector<std::uint64_t> seeds;
    std::vector<Verdict> perSeed;  ///< one per seed
    /// perSeed's when they all agree; when they differ, Partly (and text() says which seed gave what)
    Outcome outcome = Outcome::NotReproduced;
    bool fasterThanPaper = false;
    bool seedsAgree = true;
    [[nodiscard]] QString text() const;  ///< verdictText, plus which seed gave what when they differ
};
[[nodiscard]] SeededVerdict combineSeeds(const std::vector<std::uint64_t>& seeds, std::vector<Verdict> perSeed);

}  // namespace hsmc::report
