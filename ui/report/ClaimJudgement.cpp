// SPDX-License-Identifier: MIT
#include "ClaimJudgement.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace hsmc::report {

namespace {

const std::vector<GridPoint>& points()
{
    static const std::vector<GridPoint> grid = [] {
        std::vector<GridPoint> g;
        for (const auto m : {core::MismatchTerm::Sgn, core::MismatchTerm::Sat, core::MismatchTerm::None})
            for (const double s : {1.0, 0.1, 0.01, 0.001}) g.push_back({m, s});
        return g;
    }();
    return grid;
}

QString mismatchName(core::MismatchTerm m)
{
    const auto s = core::toString(m);
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

SeededVerdict judgeOn(std::size_t claim, const std::vector<std::uint64_t>& seeds,
                      const std::vector<SettingMetrics>& metrics)
{
    std::vector<Verdict> perSeed;
    for (const SettingMetrics& m : metrics) perSeed.push_back(judgeClaim(claimTable()[claim], m));
    return combineSeeds(seeds, std::move(perSeed));
}

}  // namespace

QString GridPoint::text() const
{
    return QString("mismatch %1, S_scale %2").arg(mismatchName(mismatch)).arg(sScale, 0, 'g', 6);
}

QString GridPoint::id() const
{
    return QString("%1-%2").arg(mismatchName(mismatch)).arg(sScale, 0, 'g', 6);
}

std::span<const GridPoint> claimGrid()
{
    return points();
}

QStringList JudgedClaim::holdsAt() const
{
    QStringList at;
    for (const GridVerdict& g : grid)
        if (g.verdict.outcome == Outcome::Reproduced) at << g.point.text();
    return at;
}

const JudgedClaim* ClaimJudgement::find(const QString& id, const QString& setting) const
{
    for (const JudgedClaim& c : claims)
        if (c.setting == setting && QLatin1String(c.spec().id) == id) return &c;
    return nullptr;
}

ClaimJudgement judgeAll(const ClaimJudgementInput& in)
{
    ClaimJudgement out;
    // The grid is the same for every setting (its points override the mismatch term and S_scale
    // of the default presets): judge it once per claim.
    std::vector<std::vector<GridVerdict>> grid(claimTable().size());
    if (in.grid.size() == points().size())
        for (std::size_t c = 0; c < claimTable().size(); ++c)
            for (std::size_t p = 0; p < points().size(); ++p)
                grid[c].push_back({points()[p], judgeOn(c, in.gridSeeds, in.grid[p])});
    for (qsizetype s = 0; s < in.settings.size(); ++s) {
        const auto si = static_cast<std::size_t>(s);
        for (std::size_t c = 0; c < claimTable().size(); ++c) {
            JudgedClaim j;
            j.claim = c;
            j.setting = in.settings[s];
            j.verdict = judgeOn(c, in.seeds[si], in.metrics[si]);
            j.grid = grid[c];
            out.claims.push_back(std::move(j));
        }
    }
    return out;
}

QByteArray ClaimJudgement::toJson() const
{
    QJsonArray list;
    for (const JudgedClaim& j : claims) {
        const ClaimSpec& c = j.spec();
        QJsonObject o;
        o["id"] = QString::fromLatin1(c.id);
        o["where"] = QString::fromUtf8(c.where);
        o["sentence"] = QString::fromUtf8(c.sentence);
        o["figures"] = QString::fromUtf8(c.figures);
        o["quantity"] = QString::fromUtf8(c.quantity);
        o["setting"] = j.setting;
        o["comparator"] = QString::fromUtf8(c.comparator);
        o["criterion"] = criterionText(c);
        o["verdict"] = QString::fromLatin1(outcomeKey(j.verdict.outcome));
        o["verdict_text"] = j.verdict.text();
        o["faster_than_paper"] = j.verdict.fasterThanPaper;
        o["seeds_agree"] = j.verdict.seedsAgree;
        QJsonArray measured;
        for (std::size_t i = 0; i < j.verdict.perSeed.size(); ++i) {
            const Verdict& v = j.verdict.perSeed[i];
            QJsonArray checks;
            for (const ClaimCheck& k : v.checks) {
                QJsonObject ko{
                    {"what", k.label}, {"value", number(k.value)}, {"against", number(k.against)}, {"met", k.met}};
                if (c.test == ClaimTest::Gone) {
                    ko["sign_changes"] = k.value2;
                    ko["against_sign_changes"] = k.against2;
                }
                checks.append(ko);
            }
            measured.append(QJsonObject{{"seed", static_cast<qint64>(j.verdict.seeds[i])},
                                        {"verdict", QString::fromLatin1(outcomeKey(v.outcome))},
                                        {"checks", checks}});
        }
        o["measured"] = measured;
        QJsonArray grid;
        for (const GridVerdict& g : j.grid)
            grid.append(QJsonObject{{"mismatch", mismatchName(g.point.mismatch)},
                                    {"s_scale", g.point.sScale},
                                    {"verdict", QString::fromLatin1(outcomeKey(g.verdict.outcome))},
                                    {"seeds_agree", g.verdict.seedsAgree}});
        o["grid"] = grid;
        o["holds_at"] = QJsonArray::fromStringList(j.holdsAt());
        list.append(o);
    }
    return QJsonDocument(list).toJson(QJsonDocument::Indented);
}

}  // namespace hsmc::report
