// SPDX-License-Identifier: MIT
#include "ReproduceOptions.h"

#include "ClaimJudgement.h"
#include "PaperFigures.h"

#include <cmath>

namespace hsmc::report {

std::optional<QString> checkOptions(const ReproduceOptions& o)
{
    if (o.outDir.trimmed().isEmpty()) return QStringLiteral("--out: an output directory is required");
    if (!std::isfinite(o.durationScale) || o.durationScale <= 0.0 || o.durationScale > 100.0)
        return QString("--duration-scale: must be a number > 0 and at most 100, got %1").arg(o.durationScale);
    const auto& f = o.figureSize;
    if (f.widthPx < 200 || f.widthPx > 10000 || f.heightPx < 150 || f.heightPx > 10000)
        return QString("figure size %1×%2 px: each side must be 200…10000 px (height ≥ 150)")
            .arg(f.widthPx)
            .arg(f.heightPx);
    if (!std::isfinite(f.dpi) || f.dpi < 30.0 || f.dpi > 1200.0)
        return QString("figure DPI must be 30…1200, got %1").arg(f.dpi);
    if (o.threads < 0 || o.threads > 1024)
        return QString("threads must be 0 (one per core) … 1024, got %1").arg(o.threads);
    if (const QString why = ReproductionPlan(o.settings).problem(); !why.isEmpty()) return why;
    if (o.seeds.size() > 100) return QString("at most 100 judging seeds, got %1").arg(o.seeds.size());
    if (const QString why = ReproductionPlan(expandPlan(o).settings).problem(); !why.isEmpty()) return why;
    return std::nullopt;
}

ExpandedPlan expandPlan(const ReproduceOptions& o)
{
    ExpandedPlan e;
    e.settings = o.settings;
    for (std::size_t i = 0; i < o.settings.size(); ++i) {
        const ReproductionSetting& s = o.settings[i];
        std::vector<std::size_t> judged;
        if (s.seed || o.seeds.empty()) {
            judged.push_back(i);  // judged on its own run
        } else {
            for (const std::uint64_t seed : o.seeds) {
                ReproductionSetting copy = s;
                copy.id = QString("%1~seed-%2").arg(s.id).arg(seed);  // "~": apart from any id a caller gives
                copy.seed = seed;
                copy.outputs = false;
                judged.push_back(e.settings.size());
                e.settings.push_back(copy);
            }
        }
        e.judged.push_back(std::move(judged));
    }
    if (o.grid) {
        const ReproductionSetting base = ReproductionPlan::standardSettings().front();  // the default presets
        for (const GridPoint& p : claimGrid()) {
            std::vector<std::size_t> runs;
            const std::vector<std::optional<std::uint64_t>> seeds =
                o.seeds.empty() ? std::vector<std::optional<std::uint64_t>>{std::nullopt}
                                : std::vector<std::optional<std::uint64_t>>(o.seeds.begin(), o.seeds.end());
            for (const auto& seed : seeds) {
                ReproductionSetting g = base;
                g.id = "grid~" + p.id() + (seed ? QString("~seed-%1").arg(*seed) : QString());
                g.title = p.text();
                g.seed = seed;
                g.mismatch = p.mismatch;
                g.sScale = p.sScale;
                g.outputs = false;
                runs.push_back(e.settings.size());
                e.settings.push_back(g);
            }
            e.grid.push_back(std::move(runs));
        }
    }
    return e;
}

QStringList expectedFiles(const ReproduceOptions& o)
{
    const ReproductionPlan plan(o.settings);
    QStringList files;
    for (std::size_t i = 0; i < plan.caseCount(); ++i) {
        const ReproductionCase c = plan.caseAt(i);
        if (plan.settings()[c.setting].outputs) files << plan.tracePath(c);
    }
    for (const auto& s : plan.settings()) {
        if (!s.outputs) continue;
        for (const auto& f : PaperFigures::all()) {
            files << QString("%1/%2.png").arg(s.id, PaperFigures::baseName(f));
            if (o.svg) files << QString("%1/%2.svg").arg(s.id, PaperFigures::baseName(f));
        }
    }
    files << QStringLiteral("claims.json") << QStringLiteral("report.md") << QStringLiteral("report.html");
    return files;
}

}  // namespace hsmc::report
