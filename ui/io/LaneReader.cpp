// SPDX-License-Identifier: MIT
#include "LaneReader.h"

#include "QtText.h"

#include "CoreVerdict.h"
#include "control/ControllerKind.h"
#include "sim/Scenario.h"

#include <QStringList>

namespace hsmc::io {

namespace {

QString values(int n)
{
    return n == 1 ? QStringLiteral("1 value") : QStringLiteral("%1 values").arg(n);
}

QString mismatchWords()
{
    QStringList words;
    for (auto m : {core::MismatchTerm::Sgn, core::MismatchTerm::Sat, core::MismatchTerm::None})
        words << QStringLiteral("\"%1\"").arg(qs(core::toString(m)));
    return words.join(QStringLiteral(", "));
}

}  // namespace

core::Lane LaneReader::lane(const JsonFieldReader& o, const core::Plant& plant)
{
    o.onlyKnownKeys({"controller", "c", "lambda", "k", "eta", "dbar", "mismatch", "s_scale", "fuzzy",
                     "singular_threshold", "lqr", "smc", "super_twisting"});
    core::Lane lane;
    const QString id = o.string(QStringLiteral("controller"));
    if (!core::findControllerKind(id.toStdString()))
        JsonFieldReader::refuse(QStringLiteral("%1: unknown controller \"%2\" (known: %3)")
                                    .arg(o.where(QStringLiteral("controller")), id, qs(core::controllerIdList())));
    lane.controller = id.toStdString();
    lane.params = readParameters(o, plant);
    return lane;
}

core::ControllerParams LaneReader::parameters(const JsonFieldReader& o, const core::Plant& plant)
{
    o.onlyKnownKeys({"c", "lambda", "k", "eta", "dbar", "mismatch", "s_scale", "fuzzy", "singular_threshold", "lqr",
                     "smc", "super_twisting"});
    return readParameters(o, plant);
}

core::ControllerParams LaneReader::readParameters(const JsonFieldReader& o, const core::Plant& plant)
{
    const int n = plant.subsystems();
    const QString who = qs(plant.displayName());
    // A valid starting point: each field read is tried on it alone, so core's verdict is about
    // that field; the whole set is checked at the end (the peaks' order, anything cross-field).
    const core::ControllerParams valid = core::paperParams(plant);
    core::ControllerParams p = valid;
    const QString perSubsystem = QStringLiteral("the %1 has %2 subsystems, so %3 are needed").arg(who).arg(n);

    auto each = [&](const JsonFieldReader& from, const QString& key, int count, const QString& why, auto&& slot) {
        const auto v = from.numbers(key, count, why);
        for (int i = 0; i < count; ++i) {
            const QString at = QStringLiteral("%1[%2]").arg(from.where(key)).arg(i);
            CoreVerdict::check(valid, at, v[i], [&](core::ControllerParams& q) { slot(q, i) = v[i]; });
            slot(p, i) = v[i];
        }
    };
    auto scalar = [&](const JsonFieldReader& from, const QString& key, auto&& slot) {
        const double v = from.number(key);
        CoreVerdict::check(valid, from.where(key), v, [&](core::ControllerParams& q) { slot(q) = v; });
        slot(p) = v;
    };

    each(o, QStringLiteral("c"), n, perSubsystem.arg(values(n)),
         [](core::ControllerParams& q, int i) -> double& { return q.c[i]; });
    each(o, QStringLiteral("lambda"), n - 1,
         QStringLiteral("the %1 has %2 subsystems, so %3 (n − 1) are needed").arg(who).arg(n).arg(values(n - 1)),
         [](core::ControllerParams& q, int i) -> double& { return q.lambda[i]; });
    scalar(o, QStringLiteral("k"), [](core::ControllerParams& q) -> double& { return q.k; });
    scalar(o, QStringLiteral("eta"), [](core::ControllerParams& q) -> double& { return q.eta; });
    each(o, QStringLiteral("dbar"), n, perSubsystem.arg(values(n)),
         [](core::ControllerParams& q, int i) -> double& { return q.dbar[i]; });

    const QString mismatch = o.string(QStringLiteral("mismatch"));
    const auto m = core::mismatchFromString(mismatch.toStdString());
    if (!m)
        JsonFieldReader::refuse(
            QStringLiteral("%1: must be %2, got %3")
                .arg(o.where(QStringLiteral("mismatch")), mismatchWords(), JsonFieldReader::describe(mismatch)));
    p.mismatch = *m;
    scalar(o, QStringLiteral("s_scale"), [](core::ControllerParams& q) -> double& { return q.sScale; });

    const JsonFieldReader f = o.child(QStringLiteral("fuzzy"));
    f.onlyKnownKeys({"peaks", "centres", "k1"});
    const QString seven = QStringLiteral("needs %1 (one per fuzzy set A..G)").arg(values(core::kFuzzySets));
    // The peaks are one field for the core (they must increase): read them, then judge them together.
    const auto peaks = f.numbers(QStringLiteral("peaks"), core::kFuzzySets, seven);
    core::ControllerParams withPeaks = valid;
    for (int j = 0; j < core::kFuzzySets; ++j) p.fuzzy.peaks[j] = withPeaks.fuzzy.peaks[j] = peaks[j];
    CoreVerdict::checkWhole(withPeaks, f.where(QStringLiteral("peaks")));
    const auto centres = f.numbers(QStringLiteral("centres"), core::kFuzzySets, seven);
    for (int j = 0; j < core::kFuzzySets; ++j) {
        const QString at = QStringLiteral("%1[%2]").arg(f.where(QStringLiteral("centres"))).arg(j);
        CoreVerdict::check(valid, at, centres[j], [&](core::ControllerParams& q) { q.fuzzy.centres[j] = centres[j]; });
        p.fuzzy.centres[j] = centres[j];
    }
    scalar(f, QStringLiteral("k1"), [](core::ControllerParams& q) -> double& { return q.fuzzy.k1; });

    // Optional: a safety threshold of the core, not something a preset normally changes.
    if (o.has(QStringLiteral("singular_threshold")))
        scalar(o, QStringLiteral("singular_threshold"),
               [](core::ControllerParams& q) -> double& { return q.singularThreshold; });

    // Optional: the baselines' gains (absent: the plant's defaults, as in paperParams).
    if (o.has(QStringLiteral("lqr"))) {
        const JsonFieldReader l = o.child(QStringLiteral("lqr"));
        l.onlyKnownKeys({"q", "r"});
        const int states = 2 * n;
        each(l, QStringLiteral("q"), states,
             QStringLiteral("the %1 has %2 states, so %3 (one weight per state) are needed")
                 .arg(who)
                 .arg(states)
                 .arg(values(states)),
             [](core::ControllerParams& q, int i) -> double& { return q.lqr.q[i]; });
        scalar(l, QStringLiteral("r"), [](core::ControllerParams& q) -> double& { return q.lqr.r; });
    }
    if (o.has(QStringLiteral("smc"))) {
        const JsonFieldReader sm = o.child(QStringLiteral("smc"));
        sm.onlyKnownKeys({"a", "k", "phi"});
        each(sm, QStringLiteral("a"), n, perSubsystem.arg(values(n)) + QStringLiteral(" (a[0] is 1)"),
             [](core::ControllerParams& q, int i) -> double& { return q.smc.a[i]; });
        scalar(sm, QStringLiteral("k"), [](core::ControllerParams& q) -> double& { return q.smc.k; });
        scalar(sm, QStringLiteral("phi"), [](core::ControllerParams& q) -> double& { return q.smc.phi; });
    }
    if (o.has(QStringLiteral("super_twisting"))) {
        const JsonFieldReader t = o.child(QStringLiteral("super_twisting"));
        t.onlyKnownKeys({"k1", "k2"});
        scalar(t, QStringLiteral("k1"), [](core::ControllerParams& q) -> double& { return q.twisting.k1; });
        scalar(t, QStringLiteral("k2"), [](core::ControllerParams& q) -> double& { return q.twisting.k2; });
    }

    // The fields one by one were fine; the core stays the last word on the whole.
    CoreVerdict::checkWhole(p, o.path());
    return p;
}

}  // namespace hsmc::io
