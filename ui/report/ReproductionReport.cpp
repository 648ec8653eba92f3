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

void verdicts(ReportDocument& doc, const ReproductionPlan& plan, const std::vector<SettingOutcome>& outcomes)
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
        "largest over the position states."));
    QStringList header{QStringLiteral("Claim")};
    for (const auto& s : plan.settings()) header << s.id;
    std::vector<std::vector<ReportText>> rows;
    for (std::size_t c = 0; c < outcomes.front().verdicts.size(); ++c) {
        const Verdict& v = outcomes.front().verdicts[c];
        std::vector<ReportText> row{{plain(v.id + " " + v.claim)}};
        for (const auto& o : outcomes) row.push_back({strong(outcomeText(o.verdicts[c].outcome))});
        rows.push_back(std::move(row));
    }
    doc.table(header, rows);
    for (const auto& o : outcomes) {
        doc.heading(3, o.id);
        std::vector<ReportText> items;
        for (const auto& v : o.verdicts)
            items.push_back(
                {plain(QString("Verdict %1 (%2): ").arg(v.id, o.id)), strong(outcomeText(v.outcome)),
                 plain(QString(" — %1 Criterion: %2 Measured: %3.").arg(v.claim, v.criterion, v.evidence))});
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
    verdicts(doc, plan, outcomes);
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
