// SPDX-License-Identifier: MIT
// The tuning's files; report.md and the held-out study files come from TuneReport.
#include "TuneOutput.h"

#include "QtText.h"

#include "TuneReport.h"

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

using io::qs;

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
    text += ",failures";
    // Lanes tuned together: each lane's own cost beside the combined one.
    const std::vector<std::size_t> lanes =
        run.setup.sharedLane ? core::tunedLanes(run.setup) : std::vector<std::size_t>{};
    for (const std::size_t l : lanes) text += ",cost_" + qs(run.setup.base.lanes[l].controller);
    text += only ? ",preset\n" : "\n";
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
        for (std::size_t l = 0; l < lanes.size() && l < e.cost.lanes.size(); ++l)
            text += "," + exact(e.cost.lanes[l].cost);
        text += only ? "," + paretoPresetName(k + 1, rows) + '\n' : QString('\n');
    }
    return text;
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
    const QString controller = tunedWhat(run);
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
    info.name = "Tuned " + tunedWhat(run);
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
    const TuneReport rep = tuneReport(run, figures);
    for (std::size_t i = 0; i < rep.heldOut.size(); ++i)
        if (!io::saveStudy(d.filePath(rep.heldOutFiles[static_cast<qsizetype>(i)]), io::StudyDocument{rep.heldOut[i]},
                           error))
            return false;
#ifdef HSMC_CLI_HAVE_STUDYPLOT
    const QString what =
        QString("%1 on the %2: %3, %4 evaluations")
            .arg(tunedWhat(run), qs(core::makePlant(run.setup.base.plant, run.setup.base.plantParams)->displayName()),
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
        const std::vector<double>& paper = rep.paperObjectives;
        if (paper.size() == 2 && std::isfinite(paper[0]) && std::isfinite(paper[1]))
            axes.paper = std::pair{paper[0], paper[1]};
        if (!writeFile(d.filePath("pareto.png"), ui::TuneFigures::paretoPng(run.result, axes, what), error) ||
            !writeFile(d.filePath("pareto.svg"), ui::TuneFigures::paretoSvg(run.result, axes, what), error))
            return false;
    }
#endif
    return writeFile(d.filePath("report.md"), rep.text.toUtf8(), error);
}

}  // namespace hsmc::app
