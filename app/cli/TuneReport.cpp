// SPDX-License-Identifier: MIT
// The report evaluates every set of gains with the same cost, so the comparison is on runs the
// tuner did not choose its gains from as well as on those it did. Lanes tuned together (both
// controllers, shared surfaces) are evaluated together, their cost combined as in the tuning.
#include "TuneReport.h"

#include "QtText.h"

#include "control/ControllerKind.h"
#include "model/Format.h"
#include "plants/Plant.h"
#include "study/StudyRunner.h"

#include <QTextStream>

#include <algorithm>
#include <numeric>

namespace hsmc::app {

namespace {

using io::qs;

QString shortNum(double v)
{
    return QString::number(v, 'g', 6);
}

QString upper(const std::string& controller)
{
    return qs(controller).toUpper();
}

// "err.m1 uniform in [-0.1, 0.1], …"
QString describeDraws(const std::vector<core::RandomVariable>& random)
{
    QStringList parts;
    for (const core::RandomVariable& v : random)
        parts << QString("%1 uniform in [%2, %3]").arg(qs(v.name), shortNum(v.a), shortNum(v.b));
    return parts.isEmpty() ? QString("only the disturbance varies") : parts.join(", ");
}

struct Row {
    QString label;
    core::CandidateCost cost;
    std::size_t runs = 0;  ///< draws × lanes the failures count over
};

QString table(const core::CostSpec& c, const std::vector<Row>& rows)
{
    QString t = "| gains | cost |";
    QString line = "|---|---:|";
    for (const core::CostTerm& term : c.terms) {
        t += " " + qs(core::metricId(term.metric)) + " (" + qs(core::toString(c.over)) + ") |";
        line += "---:|";
    }
    t += " failed runs |\n" + line + "---:|\n";
    for (const Row& r : rows) {
        t += "| " + r.label + " | " + shortNum(r.cost.cost) + " |";
        for (const double v : r.cost.metrics) t += " " + shortNum(v) + " |";
        t += QString(" %1 of %2 |\n").arg(r.cost.failures).arg(r.runs);
    }
    return t;
}

// A row per set of gains and, for lanes tuned together, one per lane under it.
std::vector<Row> rows(const QStringList& labels, const std::vector<core::CandidateCost>& costs,
                      const std::vector<std::string>& controllers, std::size_t draws)
{
    std::vector<Row> out;
    for (std::size_t i = 0; i < costs.size(); ++i) {
        out.push_back({labels[static_cast<qsizetype>(i)], costs[i], draws * controllers.size()});
        for (std::size_t l = 0; l < costs[i].lanes.size(); ++l)
            out.push_back(
                {labels[static_cast<qsizetype>(i)] + ", " + upper(controllers[l]) + " lane", costs[i].lanes[l], draws});
    }
    return out;
}

// A parameter's value in a set of lanes' gains: from the first lane whose controller reads it.
double valueOf(const std::vector<core::ControllerParams>& gains, const std::vector<std::string>& controllers,
               const std::string& name)
{
    for (std::size_t l = 0; l < gains.size(); ++l)
        if (core::controllerReads(controllers[l], name)) return *core::getParameter(gains[l], name);
    return *core::getParameter(gains.front(), name);
}

// The held-out cost of each set of gains by the study runner, as hsmc-cli study measures it;
// fewer results than gains when a cost term is not a study metric.
std::vector<core::CandidateCost> byStudy(const core::StudySpec& held,
                                         const std::vector<std::vector<core::ControllerParams>>& gains,
                                         const core::TuneSetup& s, std::vector<core::StudySpec>* studies)
{
    std::vector<core::CandidateCost> out;
    for (const auto& g : gains) {
        core::StudySpec h = held;
        for (std::size_t l = 0; l < g.size(); ++l) h.base.lanes[l].params = g[l];
        h.name = "Held-out draws of a tuning";
        h.description = "The draws of hsmc-cli tune's report.md held out from the tuning (seed " +
                        std::to_string(h.seed) + "), with one set of its gains.";
        std::vector<std::size_t> cells(core::cellCount(h));
        std::iota(cells.begin(), cells.end(), std::size_t{0});
        core::StudyRunOptions options;
        options.threads = s.threads;
        const std::vector<core::CellResult> results = core::runCells(h, cells, options);
        std::vector<core::CandidateCost> perLane;
        for (std::size_t l = 0; l < g.size(); ++l) {
            std::vector<core::LaneOutcome> outcomes;
            for (const core::CellResult& c : results) outcomes.push_back(c.lanes.at(l));
            auto cost = core::candidateCost(outcomes, s.cost, s.base.duration);
            if (!cost) return out;
            perLane.push_back(std::move(*cost));
        }
        out.push_back(core::combineLanes(std::move(perLane)));
        studies->push_back(std::move(h));
    }
    return out;
}

}  // namespace

QString tunedWhat(const TuneRun& run)
{
    if (run.setup.sharedLane) return "HRSMC and HRFSMC (shared surfaces)";
    return qs(core::controllerKind(run.controller.toStdString()).displayName);
}

TuneReport tuneReport(const TuneRun& run, bool figures)
{
    TuneReport rep;
    const core::TuneSetup& s = run.setup;
    const core::TuneResult& r = run.result;
    const auto plant = core::makePlant(s.base.plant, s.base.plantParams);
    const std::vector<std::size_t> lanes = core::tunedLanes(s);
    core::Scenario lone = s.base;
    lone.lanes.clear();
    std::vector<std::string> controllers;
    std::vector<core::ControllerParams> preset, paper, tuned;
    const core::Scenario paperCase = core::Scenario::paper(s.base.plant, s.base.lanes[s.lane].params.fuzzy.k1);
    for (const std::size_t l : lanes) {
        lone.lanes.push_back(s.base.lanes[l]);
        controllers.push_back(s.base.lanes[l].controller);
        preset.push_back(s.base.lanes[l].params);
        const auto inPaper = core::findLane(paperCase, controllers.back());
        paper.push_back(paperCase.lanes[inPaper.value_or(0)].params);
        tuned.push_back(r.tuned.lanes[l].params);
    }
    const bool presetIsPaper = core::differencesFromPaper(lone).empty();

    const auto random = s.random.empty() ? core::defaultDraws(lone) : s.random;
    // Held out: as many draws as the tuning had (16 at least, also for a nominal tuning), of another seed.
    const std::size_t heldOut = std::max<std::size_t>(s.robust, 16);
    const core::StudySpec tuning = core::drawStudy(lone, random, std::max<std::size_t>(s.robust, 1), s.seed);
    const core::StudySpec held = core::drawStudy(lone, random, heldOut, core::heldOutSeed(s.seed));
    const core::TuneEvaluator onTuning(lone, s.cost, s.robust > 0 ? &tuning : nullptr, s.threads);
    std::vector<std::vector<core::ControllerParams>> gains{paper, tuned};
    QStringList labels{"the paper's", "tuned"};
    rep.heldOutFiles = QStringList{"heldout-paper.json", "heldout-tuned.json"};
    if (!presetIsPaper) {
        gains.insert(gains.begin() + 1, preset);
        labels.insert(1, "the preset's");
        rep.heldOutFiles.insert(1, "heldout-preset.json");
    }
    const auto a = onTuning.evaluateLanes(gains);
    // The held-out rows come from the study runner, as hsmc-cli study measures the study files
    // written beside the report; a cost term a study does not report (iae_x1, u2) falls back on
    // the tuner's evaluator over the same draws.
    std::vector<core::CandidateCost> b = byStudy(held, gains, s, &rep.heldOut);
    const bool measuredByStudy = b.size() == gains.size();
    if (!measuredByStudy) {
        rep.heldOut.clear();
        b = core::TuneEvaluator(lone, s.cost, &held, s.threads).evaluateLanes(gains);
    }
    rep.paperObjectives = a[0].objectives;

    QTextStream out(&rep.text);
    out << "# Tuning " << tunedWhat(run) << " on the " << qs(plant->displayName()) << "\n\n"
        << "- algorithm: " << qs(core::toString(s.algorithm)) << ", population " << r.population << " × "
        << r.generations << " generations, budget " << s.budget << " evaluations, seed " << s.seed << '\n'
        << "- evaluations done: " << r.evaluations.size() << (r.cancelled ? " (stopped by the user)" : "") << ", in "
        << QString::number(run.wallSeconds, 'f', 2) << " s\n"
        << "- runs of " << s.base.duration << " s, "
        << (s.robust > 0
                ? QString("robust over %1 draws (%2; each with its own disturbance sequence), aggregated by %3")
                      .arg(s.robust)
                      .arg(describeDraws(random))
                      .arg(qs(core::toString(s.cost.over)))
                : QString("on the nominal case"))
        << '\n'
        << "- cost:";
    for (std::size_t i = 0; i < s.cost.terms.size(); ++i)
        out << (i ? " + " : " ") << shortNum(s.cost.terms[i].weight) << " × "
            << qs(core::metricId(s.cost.terms[i].metric));
    out << (s.algorithm == core::TuneAlgorithm::Nsga2 ? " (two objectives; the tuned point is the front's lowest sum)"
                                                      : " (summed)")
        << "; a run that falls, diverges or turns singular costs " << shortNum(s.cost.penalty) << " × (2 − t_end/T)\n";
    if (lanes.size() > 1)
        out << "- both controllers with shared surfaces: a candidate is one set of the parameters both read, which "
               "both lanes take, plus each one's own switching parameters; every draw runs the two lanes side by "
               "side on the same draw, and a candidate's cost (each objective, each metric) is the mean of the "
               "two lanes', each aggregated over the draws first, so a fall in either lane counts\n";
    out << "\n## Gains\n\n| parameter | paper | tuned | search range |\n|---|---:|---:|---|\n";
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        const std::string& name = r.parameters[i];
        QString who;
        if (lanes.size() > 1) {
            QStringList readers;
            for (const std::string& c : controllers)
                if (core::controllerReads(c, name)) readers << upper(c);
            who = readers.size() == static_cast<qsizetype>(controllers.size()) ? " (shared)"
                                                                               : " (" + readers.join(", ") + ")";
        }
        out << "| " << qs(name) << who << " | " << shortNum(valueOf(paper, controllers, name)) << " | "
            << shortNum(valueOf(tuned, controllers, name)) << " | [" << shortNum(r.bounds[i].first) << ", "
            << shortNum(r.bounds[i].second) << "] |\n";
    }
    if (figures) {
        out << "\n## Convergence\n\n![The best cost so far against the evaluation](convergence.png)\n";
        if (!r.pareto.empty())
            out << "\n## Pareto front\n\n![Every evaluation's two objectives, the non-dominated front and the "
                   "paper's gains](pareto.png)\n";
    }
    out << "\n## On the tuning draws\n\n"
        << table(s.cost, rows(labels, a, controllers, onTuning.drawCount())) << "\n## On held-out draws (" << heldOut
        << " draws of another seed, not tuned on)\n\n";
    if (measuredByStudy) {
        out << "Measured by the study runner, as `hsmc-cli study` measures a Monte-Carlo study (seed " << held.seed
            << "): the cost is computed from each draw's metrics as above. Rerun a row with "
            << "`hsmc-cli study DIR/FILE --out OUT` on its file:";
        for (qsizetype i = 0; i < labels.size(); ++i)
            out << (i ? ", " : " ") << labels[i] << " `" << rep.heldOutFiles[i] << "`";
        out << ".\n\n";
    } else {
        out << "Measured by the tuner's own evaluator over a Monte-Carlo study's draws (seed " << held.seed
            << "): a study reports neither iae_x1 nor u2, so this cost cannot be measured by hsmc-cli study.\n\n";
    }
    out << table(s.cost, rows(labels, b, controllers, heldOut)) << '\n' << "Check with the lab's own runs:";
    for (std::size_t l = 0; l < controllers.size(); ++l)
        out << (l ? " and" : "") << " `hsmc-cli run --preset tuned.json --controller " << qs(controllers[l]) << "`";
    out << ".\n";
    out.flush();
    if (!measuredByStudy) rep.heldOutFiles.clear();
    return rep;
}

}  // namespace hsmc::app
