// SPDX-License-Identifier: MIT
#include "ReproductionReport.h"

#include "PaperFigures.h"
#include "plants/Plant.h"

#include <QSet>

#include <cmath>

namespace hsmc::report {

namespace {

QString cell(double v, int decimals)
{
    return std::isnan(v) ? QStringLiteral("—") : QString::number(v, 'f', decimals);
}

QString fromStd(std::string_view s)
{
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString g(double v)
{
    return QString::number(v, 'g', 6);
}

void howItRan(ReportDocument& doc, const ReproduceOptions& options, const ReproductionPlan& plan,
              std::span<const CaseRun> runs)
{
    doc.paragraph(QStringLiteral("Rerun with:"));
    doc.codeBlock(ReproductionReport::command(options));

    QSet<std::uint64_t> seeds;
    for (const auto& r : runs) seeds.insert(r.scenario.sim.seed);
    const auto& s0 = runs.front().scenario.sim;
    const QString disturbance = s0.disturbance ? QString("d_i = %1·(2r − 1)").arg(g(s0.amplitude)) : QString("off");
    const QString seed = seeds.size() == 1 ? QString("with seed %1, the same for every run").arg(s0.seed)
                                           : QStringLiteral("with the seed of each setting (table below)");
    const QString integration = s0.integrator == core::Integrator::Rk4
                                    ? QString("%1 RK4 substeps").arg(s0.substeps)
                                    : QStringLiteral("the error-controlled integrator");
    doc.paragraph(QString("Every case is a built-in preset (resources/presets), run for its paper duration × %1 "
                          "(Pendubot %2 s, cart double pendulum %3 s); Ts = %4 s, %5, disturbance %6 %7; HRSMC and "
                          "HRFSMC run side by side on copies of the plant from the same x0 with the same disturbance "
                          "sequence.")
                      .arg(g(options.durationScale), g(runs[plan.caseIndex(0, 0, 0)].scenario.duration),
                           g(runs[plan.caseIndex(0, 1, 0)].scenario.duration), g(s0.ts), integration, disturbance,
                           seed));

    std::vector<std::vector<ReportText>> rows;
    for (std::size_t si = 0; si < plan.settings().size(); ++si) {
        const auto& sc = runs[plan.caseIndex(si, 0, 0)].scenario;
        const auto fuzzy = core::findLane(sc, "hrfsmc").value_or(0);
        ReportText presets;
        for (std::size_t pi = 0; pi < ReproductionPlan::plants().size(); ++pi)
            for (std::size_t ki = 0; ki < ReproductionPlan::k1Values().size(); ++ki) {
                if (!presets.empty()) presets.push_back(plain(QStringLiteral(", ")));
                presets.push_back(code(plan.presetPath({si, pi, ki}).section(QLatin1Char('/'), -1)));
            }
        rows.push_back({{plain(plan.settings()[si].id)},
                        {plain(fromStd(core::toString(sc.lanes[fuzzy].params.mismatch)))},
                        {plain(g(sc.lanes[fuzzy].params.sScale))},
                        {plain(QString::number(sc.sim.seed))},
                        presets});
    }
    doc.table({"Setting", "Mismatch term", "S_scale", "Seed", "Presets"}, rows);
}

// What a claim is compared with, for people: "HRSMC", or "the paper's 0.6 s".
QString comparatorText(const ClaimSpec& c)
{
    const QString id = QString::fromUtf8(c.comparator);
    if (id == QLatin1String("hrsmc")) return QStringLiteral("HRSMC");
    return c.test == ClaimTest::About ? QString("the paper's %1 s").arg(c.seconds) : id;
}

QString seedList(const std::vector<std::uint64_t>& seeds)
{
    QStringList l;
    for (const auto s : seeds) l << QString::number(s);
    return l.join(QStringLiteral(", "));
}

void verdicts(ReportDocument& doc, const ReproductionPlan& plan, const ClaimJudgement& claims,
              const std::vector<std::uint64_t>& gridSeeds)
{
    doc.heading(2, QStringLiteral("Verdicts"));
    doc.paragraph({plain(QStringLiteral(
                       "What a faithful simulation of the method is expected to show (Help ▸ Method, section 7, "
                       "and the help page \"Reproducing the paper's figures\"): convergence and the ordering of speeds "
                       "are reproduced; chattering is reduced, not removed, unless the mismatch term is ")),
                   code(QStringLiteral("none")), plain(QStringLiteral(" or ")), code(QStringLiteral("sat")),
                   plain(QStringLiteral("; \"k1 = 5 chatters more\" only when the fuzzy input saturates early "
                                        "(S_scale ≈ 0.001)."))});
    doc.paragraph(QStringLiteral(
        "Settling time = the last time |x_j| is outside 2 % of its peak |x_j|; whole-plant settling = the "
        "largest over the position states. Each claim names what it is compared with: HRSMC, or the time the paper "
        "states. The general statements of Section 5.1 (G1–G6) are each judged against HRSMC: read against each "
        "other, \"a smaller k1 … the transient will be larger\" and \"a larger k1 … larger transient\" cannot "
        "both hold."));
    if (!claims.claims.empty()) {
        const auto& seeds = claims.claims.front().verdict.seeds;
        doc.paragraph(QString("Every claim is judged on the disturbance seeds %1 (runs of metrics only, beside the "
                              "runs drawn in the figures); a verdict that differs between seeds says so and is "
                              "partly. Where a claim is not reproduced, the grid — mismatch term sgn, sat, "
                              "none × S_scale 1, 0.1, 0.01, 0.001 on the default presets, every point run on the "
                              "seeds %2 — names the settings under which it is (on every seed). claims.json holds "
                              "the same verdicts, with every number behind them.")
                          .arg(seedList(seeds), seedList(gridSeeds)));
    }
    QStringList header{QStringLiteral("Claim"), QStringLiteral("The paper says"), QStringLiteral("Compared with")};
    for (const auto& s : plan.settings()) header << s.id;
    std::vector<std::vector<ReportText>> rows;
    for (std::size_t c = 0; c < claimTable().size(); ++c) {
        const ClaimSpec& spec = claimTable()[c];
        std::vector<ReportText> row{
            {plain(QString::fromLatin1(spec.id))},
            {plain(QString("“%1” (%2)").arg(QString::fromUtf8(spec.sentence), QString::fromUtf8(spec.figures)))},
            {plain(comparatorText(spec))}};
        for (const auto& s : plan.settings()) {
            const JudgedClaim* j = claims.find(QString::fromLatin1(spec.id), s.id);
            if (!j) {
                row.push_back({plain(QStringLiteral("—"))});
                continue;
            }
            ReportText cell{strong(verdictText(j->verdict.outcome, j->verdict.fasterThanPaper))};
            if (!j->verdict.seedsAgree) cell.push_back(plain(QStringLiteral(", seeds differ")));
            if (j->verdict.outcome != Outcome::Reproduced && !j->holdsAt().isEmpty())
                cell.push_back(plain(QString("; holds at %1 of the 12 grid points").arg(j->holdsAt().size())));
            row.push_back(cell);
        }
        rows.push_back(std::move(row));
    }
    doc.table(header, rows);
    for (const auto& s : plan.settings()) {
        doc.heading(3, s.id);
        std::vector<ReportText> items;
        for (const JudgedClaim& j : claims.claims) {
            if (j.setting != s.id) continue;
            const ClaimSpec& spec = j.spec();
            const Verdict& first = j.verdict.perSeed.front();
            QString text =
                QString(" — “%1” (%2; %3) Measured: %4, compared with %5. Criterion: %6 Numbers (seed %7): %8.")
                    .arg(QString::fromUtf8(spec.sentence), QString::fromUtf8(spec.where),
                         QString::fromUtf8(spec.figures), QString::fromUtf8(spec.quantity), comparatorText(spec),
                         criterionText(spec))
                    .arg(j.verdict.seeds.front())
                    .arg(first.evidence);
            if (!j.verdict.seedsAgree) text += " The seeds differ: " + j.verdict.text() + ".";
            if (j.verdict.outcome != Outcome::Reproduced && !j.grid.empty()) {
                const QStringList at = j.holdsAt();
                text += at.isEmpty() ? QStringLiteral(" On the grid it holds nowhere.")
                                     : " On the grid it holds at: " + at.join(QStringLiteral("; ")) + ".";
            }
            items.push_back({plain(QString("Verdict %1 (%2): ").arg(QString::fromLatin1(spec.id), s.id)),
                             strong(outcomeText(j.verdict.outcome)),
                             plain(j.verdict.fasterThanPaper ? QStringLiteral(" (faster than the paper)") : QString()),
                             plain(text)});
        }
        doc.bulletList(items);
    }
}

void metrics(ReportDocument& doc, const ReproductionPlan& plan, std::span<const CaseRun> runs)
{
    doc.heading(2, QStringLiteral("Metrics"));
    for (std::size_t si = 0; si < plan.settings().size(); ++si) {
        for (std::size_t pi = 0; pi < ReproductionPlan::plants().size(); ++pi) {
            const auto plant = core::makePlant(ReproductionPlan::plants()[pi].id);
            const QString u = fromStd(plant->inputUnit());
            const CaseRun& small = runs[plan.caseIndex(si, pi, 0)];
            const CaseRun& large = runs[plan.caseIndex(si, pi, 1)];
            auto lane = [](const CaseRun& r, std::string_view id) -> const core::Metrics& {
                static const core::Metrics none{};
                const auto i = core::findLane(r.scenario, id);
                return i && *i < r.metrics.size() ? r.metrics[*i] : none;
            };
            const core::Metrics* ms[] = {&lane(small, "hrsmc"), &lane(small, "hrfsmc"), &lane(large, "hrfsmc")};
            doc.heading(3, QString("%1, %2").arg(ReproductionPlan::plantTitle(pi), plan.settings()[si].title));
            std::vector<QStringList> rows;
            auto row = [&](const QString& name, auto get, int decimals) {
                QStringList r{name};
                for (const auto* m : ms) r << cell(get(*m), decimals);
                rows.push_back(r);
            };
            for (int j = 0; j < plant->states(); j += 2)
                row(
                    "settling time of " + QString::fromStdString(plant->stateName(j)) + " [s]",
                    [j](const core::Metrics& m) { return m.settlingTime[static_cast<std::size_t>(j)]; }, 3);
            row(
                "whole-plant settling time [s]", [](const core::Metrics& m) { return m.settlingTimeAll(); }, 3);
            row(
                "peak |u| [" + u + "]", [](const core::Metrics& m) { return m.peakAbsU; }, 3);
            row(
                "chattering index Σ|Δu|/T [" + u + "/s]", [](const core::Metrics& m) { return m.chatteringIndex; }, 2);
            row(
                "RMS of u over the last second [" + u + "]", [](const core::Metrics& m) { return m.rmsULastSecond; },
                4);
            row(
                "sign changes of u over the last second",
                [](const core::Metrics& m) { return double(m.signChangesLastSecond); }, 0);
            doc.table({"Metric", "HRSMC", "HRFSMC k1 = " + ReproductionPlan::k1Text(0),
                       "HRFSMC k1 = " + ReproductionPlan::k1Text(1)},
                      rows);
        }
    }
}

void figures(ReportDocument& doc, const ReproductionPlan& plan)
{
    doc.heading(2, QStringLiteral("Figures"));
    doc.paragraph(QString("Each figure: (a) the whole run, (b) the paper's zoom window. The colours are the lab's "
                          "(HRSMC blue, HRFSMC orange); HRFSMC with k1 = 5 is %1. Pendubot angles are controller "
                          "coordinates (x1 = q1 − π/2, x3 = q2); for the cart double pendulum θ1 = x3 and "
                          "θ2 = x1 + x3.")
                      .arg(QLatin1String(kHrfsmcLargeK1ColourName)));
    for (const auto& s : plan.settings()) {
        if (!s.outputs) continue;
        doc.heading(3, s.title);
        for (const auto& f : PaperFigures::all())
            doc.figure(QString("%1/%2.png").arg(s.id, PaperFigures::baseName(f)), PaperFigures::title(f, s));
    }
}

}  // namespace

QString ReproductionReport::command(const ReproduceOptions& options)
{
    if (!options.command.isEmpty()) return options.command;
    QString c = "hsmc-cli reproduce --out " + options.outDir;
    if (options.durationScale != 1.0) c += " --duration-scale " + QString::number(options.durationScale, 'g', 17);
    return c;
}

ReportDocument ReproductionReport::build(const ReproduceOptions& options, const ReproductionPlan& plan,
                                         std::span<const CaseRun> runs, const std::vector<SettingOutcome>& outcomes,
                                         const ClaimJudgement& claims, const std::vector<std::uint64_t>& gridSeeds,
                                         const QStringList& files, const QStringList& warnings)
{
    ReportDocument doc(QStringLiteral("HSMC Lab — reproduction of the paper's Figures 7–13 and 15–23"));
    howItRan(doc, options, plan, runs);
    if (options.durationScale != 1.0)
        doc.paragraph({strong(QStringLiteral("Note:")),
                       plain(QStringLiteral(" the runs are shortened, so settling times are capped by the run length "
                                            "and the verdicts below do not judge the paper; rerun without --short / "
                                            "--duration-scale for that."))});
    if (!warnings.isEmpty()) {
        doc.paragraph({strong(QStringLiteral("Warnings:"))});
        std::vector<ReportText> items;
        for (const auto& w : warnings) items.push_back({plain(w)});
        doc.bulletList(items);
    }
    (void)outcomes;
    verdicts(doc, plan, claims, gridSeeds);
    metrics(doc, plan, runs);
    figures(doc, plan);
    doc.heading(2, QStringLiteral("Files"));
    std::vector<ReportText> items;
    for (const auto& f : files) items.push_back({code(f)});
    items.push_back(
        {code(QStringLiteral("report.md")), plain(QStringLiteral(", ")), code(QStringLiteral("report.html"))});
    doc.bulletList(items);
    return doc;
}

}  // namespace hsmc::report
