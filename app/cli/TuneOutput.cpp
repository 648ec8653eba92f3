// SPDX-License-Identifier: MIT
// The tuning's files. The report evaluates the paper's gains (and the preset's, when they differ)
// and the tuned gains with the same cost on the tuning draws and on held-out draws of another seed,
// so the comparison is on runs the tuner did not choose its gains from.
#include "TuneOutput.h"

#include "control/ControllerKind.h"
#include "model/Format.h"
#include "plants/Plant.h"

#include "Preset.h"
#include "SafeFile.h"
#include "StudyFile.h"

#ifdef HSMC_CLI_HAVE_STUDYPLOT
#include "study/TuneFigures.h"
#endif

#include <QDir>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hsmc::app {

namespace {

QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString exact(double v)
{
    return QString::number(v, 'g', 17);
}

QString shortNum(double v)
{
    return QString::number(v, 'g', 6);
}

bool writeFile(const QString& path, const QByteArray& bytes, QString* error)
{
    io::SafeFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) < 0 || !f.commit()) {
        if (error) *error = f.errorString();
        return false;
    }
    return true;
}

QString metricsHeader(const core::CostSpec& c)
{
    QString h;
    for (const core::CostTerm& t : c.terms) h += "," + qs(core::metricId(t.metric));
    return h;
}

}  // namespace

QString paretoPresetName(std::size_t rank, std::size_t points)
{
    // Three digits at least, more for a front of a thousand points, so the files sort by rank.
    const int width = std::max(3, static_cast<int>(QString::number(points).size()));
    return QString("pareto/point-%1.json").arg(rank, width, 10, QChar('0'));
}

namespace {

QString evaluationsCsv(const TuneRun& run, const std::vector<std::size_t>* only)
{
    const core::TuneResult& r = run.result;
    const core::CostSpec& c = run.setup.cost;
    QString text = only ? "rank,evaluation" : "evaluation";
    for (const std::string& p : r.parameters) text += "," + qs(p);
    text += only ? ",cost" + metricsHeader(c) : ",cost,best_cost" + metricsHeader(c);
    for (const core::CostTerm& t : c.terms) text += ",objective_" + qs(core::metricId(t.metric));
    text += only ? ",failures,preset\n" : ",failures\n";
    const std::size_t rows = only ? only->size() : r.evaluations.size();
    double best = INFINITY;  // the best cost so far: the convergence curve
    for (std::size_t k = 0; k < rows; ++k) {
        const core::TuneEvaluation& e = r.evaluations[only ? (*only)[k] : k];
        text += only ? QString("%1,%2").arg(k + 1).arg(e.index) : QString::number(e.index);
        for (const double v : e.values) text += "," + exact(v);
        text += "," + exact(e.cost.cost);
        best = std::min(best, e.cost.cost);
        if (!only) text += "," + exact(best);
        for (const double v : e.cost.metrics) text += "," + exact(v);
        for (const double v : e.cost.objectives) text += "," + exact(v);
        text += "," + QString::number(e.cost.failures);
        text += only ? "," + paretoPresetName(k + 1, rows) + '\n' : QString('\n');
    }
    return text;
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
};

QString table(const core::CostSpec& c, const std::vector<Row>& rows, std::size_t draws)
{
    QString t = "| gains | cost |";
    QString line = "|---|---:|";
    for (const core::CostTerm& term : c.terms) {
        t += " " + qs(core::metricId(term.metric)) + " (" + qs(core::toString(c.over)) + ") |";
        line += "---:|";
    }
    t += " failed draws |\n" + line + "---:|\n";
    for (const Row& r : rows) {
        t += "| " + r.label + " | " + shortNum(r.cost.cost) + " |";
        for (const double v : r.cost.metrics) t += " " + shortNum(v) + " |";
        t += QString(" %1 of %2 |\n").arg(r.cost.failures).arg(draws);
    }
    return t;
}

// The held-out studies' files, in the report's row order.
QStringList heldOutFiles(bool presetIsPaper)
{
    return presetIsPaper ? QStringList{"heldout-paper.json", "heldout-tuned.json"}
                         : QStringList{"heldout-paper.json", "heldout-preset.json", "heldout-tuned.json"};
}

// The report; *paper gets the paper's gains' objectives on the tuning draws (for the Pareto plot),
// *heldOutStudies the held-out studies its rows were measured on (empty when the study runner
// could not measure the cost).
QString report(const TuneRun& run, bool figures, std::vector<double>* paperObjectives,
               std::vector<core::StudySpec>* heldOutStudies, bool* presetIsPaperOut)
{
    const core::TuneSetup& s = run.setup;
    const core::TuneResult& r = run.result;
    const auto plant = core::makePlant(s.base.plant, s.base.plantParams);
    core::Scenario lone = s.base;
    lone.lanes = {s.base.lanes[s.lane]};
    const core::ControllerParams preset = lone.lanes[0].params;
    const core::ControllerParams paper = core::Scenario::paper(s.base.plant, preset.fuzzy.k1).lanes[0].params;
    const core::ControllerParams tuned = r.tuned.lanes[s.lane].params;
    const bool presetIsPaper = core::differencesFromPaper(lone).empty();
    *presetIsPaperOut = presetIsPaper;

    const auto random = s.random.empty() ? core::defaultDraws(lone) : s.random;
    // Held out: as many draws as the tuning had (16 at least, also for a nominal tuning), of another seed.
    const std::size_t heldOut = std::max<std::size_t>(s.robust, 16);
    const core::StudySpec tuning = core::drawStudy(lone, random, std::max<std::size_t>(s.robust, 1), s.seed);
    const core::StudySpec held = core::drawStudy(lone, random, heldOut, core::heldOutSeed(s.seed));
    const core::TuneEvaluator onTuning(lone, s.cost, s.robust > 0 ? &tuning : nullptr, s.threads);
    std::vector<core::ControllerParams> gains{paper, tuned};
    std::vector<QString> labels{"the paper's", "tuned"};
    const QStringList files = heldOutFiles(presetIsPaper);
    if (!presetIsPaper) {
        gains.insert(gains.begin() + 1, preset);
        labels.insert(labels.begin() + 1, "the preset's");
    }
    const auto a = onTuning.evaluate(gains);
    // The held-out rows come from the study runner, as hsmc-cli study measures the study files
    // written beside the report; a cost term a study does not report (iae_x1, u2) falls back on
    // the tuner's evaluator over the same draws.
    std::vector<core::CandidateCost> b;
    heldOutStudies->clear();
    for (const core::ControllerParams& g : gains) {
        core::StudySpec h = held;
        h.base.lanes[0].params = g;
        h.name = "Held-out draws of a tuning";
        h.description = "The draws of hsmc-cli tune's report.md held out from the tuning (seed " +
                        std::to_string(h.seed) + "), with one set of its gains.";
        std::vector<std::size_t> cells(core::cellCount(h));
        std::iota(cells.begin(), cells.end(), std::size_t{0});
        core::StudyRunOptions options;
        options.threads = s.threads;
        std::vector<core::LaneOutcome> outcomes;
        for (const core::CellResult& c : core::runCells(h, cells, options)) outcomes.push_back(c.lanes.at(0));
        auto cost = core::candidateCost(outcomes, s.cost, s.base.duration);
        if (!cost) break;
        b.push_back(std::move(*cost));
        heldOutStudies->push_back(std::move(h));
    }
    const bool byStudy = b.size() == gains.size();
    if (!byStudy) {
        heldOutStudies->clear();
        b = core::TuneEvaluator(lone, s.cost, &held, s.threads).evaluate(gains);
    }
    *paperObjectives = a[0].objectives;
    std::vector<Row> rowsA, rowsB;
    for (std::size_t i = 0; i < gains.size(); ++i) {
        rowsA.push_back({labels[i], a[i]});
        rowsB.push_back({labels[i], b[i]});
    }

    QString m;
    QTextStream out(&m);
    const core::ControllerKind& kind = core::controllerKind(run.controller.toStdString());
    out << "# Tuning " << qs(kind.displayName) << " on the " << qs(plant->displayName()) << "\n\n"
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
        << "; a run that falls, diverges or turns singular costs " << shortNum(s.cost.penalty) << " × (2 − t_end/T)\n\n"
        << "## Gains\n\n| parameter | paper | tuned | search range |\n|---|---:|---:|---|\n";
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        const std::string& name = r.parameters[i];
        out << "| " << qs(name) << " | " << shortNum(*core::getParameter(paper, name)) << " | "
            << shortNum(*core::getParameter(tuned, name)) << " | [" << shortNum(r.bounds[i].first) << ", "
            << shortNum(r.bounds[i].second) << "] |\n";
    }
    if (figures) {
        out << "\n## Convergence\n\n![The best cost so far against the evaluation](convergence.png)\n";
        if (!r.pareto.empty())
            out << "\n## Pareto front\n\n![Every evaluation's two objectives, the non-dominated front and the "
                   "paper's gains](pareto.png)\n";
    }
    out << "\n## On the tuning draws\n\n"
        << table(s.cost, rowsA, onTuning.drawCount()) << "\n## On held-out draws (" << heldOut
        << " draws of another seed, not tuned on)\n\n";
    if (byStudy) {
        out << "Measured by the study runner, as `hsmc-cli study` measures a Monte-Carlo study (seed " << held.seed
            << "): the cost is computed from each draw's metrics as above. Rerun a row with "
            << "`hsmc-cli study DIR/FILE --out OUT` on its file:";
        for (std::size_t i = 0; i < gains.size(); ++i) out << (i ? ", " : " ") << labels[i] << " `" << files[i] << "`";
        out << ".\n\n";
    } else {
        out << "Measured by the tuner's own evaluator over a Monte-Carlo study's draws (seed " << held.seed
            << "): a study reports neither iae_x1 nor u2, so this cost cannot be measured by hsmc-cli study.\n\n";
    }
    out << table(s.cost, rowsB, heldOut) << '\n'
        << "Check with the lab's own runs: `hsmc-cli run --preset tuned.json --controller " << run.controller << "`.\n";
    out.flush();
    return m;
}

// One preset per point of the front, numbered by its rank in pareto.csv, then pareto.csv itself
// (its preset column names them, so a front on file always has its presets beside it).
bool writePareto(const QDir& d, const TuneRun& run, QString* error)
{
    const auto& front = run.result.pareto;
    if (!front.empty() && !QDir().mkpath(d.filePath("pareto"))) {
        if (error) *error = "cannot create the directory " + d.filePath("pareto");
        return false;
    }
    const QString controller = qs(core::controllerKind(run.controller.toStdString()).displayName);
    const auto& terms = run.setup.cost.terms;
    for (std::size_t k = 0; k < front.size(); ++k) {
        const core::TuneEvaluation& e = run.result.evaluations[front[k]];
        io::PresetInfo info;
        info.name = QString("Tuned %1, Pareto point %2 of %3").arg(controller).arg(k + 1).arg(front.size());
        QStringList objectives;
        for (std::size_t t = 0; t < terms.size() && t < e.cost.objectives.size(); ++t)
            objectives << QString("%1 × %2 = %3")
                              .arg(shortNum(terms[t].weight), qs(core::metricId(terms[t].metric)),
                                   shortNum(e.cost.objectives[t]));
        info.description = QString("Point %1 of the front of hsmc-cli tune (nsga2, seed %2), evaluation %3: %4.")
                               .arg(k + 1)
                               .arg(run.setup.seed)
                               .arg(e.index)
                               .arg(objectives.join(", "));
        const core::Scenario s = core::evaluatedScenario(run.setup, run.result, front[k]);
        if (!io::savePreset(d.filePath(paretoPresetName(k + 1, front.size())), s, info, error)) return false;
    }
    return writeFile(d.filePath("pareto.csv"), evaluationsCsv(run, &front).toUtf8(), error);
}

}  // namespace

bool writeTuneOutputs(const QString& dir, const TuneRun& run, QString* error)
{
    if (!QDir().mkpath(dir)) {
        if (error) *error = "cannot create the directory " + dir;
        return false;
    }
    const QDir d(dir);
    io::PresetInfo info;
    const core::TuneEvaluation& best = run.result.evaluations[run.result.best];
    info.name = "Tuned " + qs(core::controllerKind(run.controller.toStdString()).displayName);
    info.description = QString("Gains tuned by hsmc-cli tune (%1, seed %2, %3 evaluations): cost %4.")
                           .arg(qs(core::toString(run.setup.algorithm)))
                           .arg(run.setup.seed)
                           .arg(run.result.evaluations.size())
                           .arg(best.cost.cost, 0, 'g', 6);
    if (!io::savePreset(d.filePath("tuned.json"), run.result.tuned, info, error)) return false;
    if (!writeFile(d.filePath("evaluations.csv"), evaluationsCsv(run, nullptr).toUtf8(), error)) return false;
    const bool multi = run.setup.algorithm == core::TuneAlgorithm::Nsga2;
    if (multi && !writePareto(d, run, error)) return false;
#ifdef HSMC_CLI_HAVE_STUDYPLOT
    constexpr bool figures = true;
#else
    constexpr bool figures = false;
#endif
    std::vector<double> paper;
    std::vector<core::StudySpec> heldOut;
    bool presetIsPaper = true;
    const QString text = report(run, figures, &paper, &heldOut, &presetIsPaper);
    const QStringList files = heldOutFiles(presetIsPaper);
    for (std::size_t i = 0; i < heldOut.size(); ++i)
        if (!io::saveStudy(d.filePath(files[static_cast<qsizetype>(i)]), io::StudyDocument{heldOut[i]}, error))
            return false;
#ifdef HSMC_CLI_HAVE_STUDYPLOT
    const QString what = QString("%1 on the %2: %3, %4 evaluations")
                             .arg(qs(core::controllerKind(run.controller.toStdString()).displayName),
                                  qs(core::makePlant(run.setup.base.plant, run.setup.base.plantParams)->displayName()),
                                  qs(core::toString(run.setup.algorithm)))
                             .arg(run.result.evaluations.size());
    if (!writeFile(d.filePath("convergence.png"), ui::TuneFigures::convergencePng(run.result, what), error) ||
        !writeFile(d.filePath("convergence.svg"), ui::TuneFigures::convergenceSvg(run.result, what), error))
        return false;
    if (multi && !run.result.pareto.empty()) {
        ui::TuneParetoAxes axes;
        const auto& terms = run.setup.cost.terms;
        axes.x = shortNum(terms[0].weight) + " × " + qs(core::metricId(terms[0].metric));
        axes.y = shortNum(terms[1].weight) + " × " + qs(core::metricId(terms[1].metric));
        if (paper.size() == 2 && std::isfinite(paper[0]) && std::isfinite(paper[1]))
            axes.paper = std::pair{paper[0], paper[1]};
        if (!writeFile(d.filePath("pareto.png"), ui::TuneFigures::paretoPng(run.result, axes, what), error) ||
            !writeFile(d.filePath("pareto.svg"), ui::TuneFigures::paretoSvg(run.result, axes, what), error))
            return false;
    }
#endif
    return writeFile(d.filePath("report.md"), text.toUtf8(), error);
}

}  // namespace hsmc::app
