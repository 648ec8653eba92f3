// SPDX-License-Identifier: MIT
// `hsmc-cli tune`: the options into a core::TuneSetup (every one checked before anything runs),
// the tuning with progress on standard error and Ctrl+C as a clean stop, then the files.
#include "TuneCommand.h"

#include "CliCommands.h"  // exit codes
#include "Console.h"
#include "OptionValues.h"
#include "SlurmCommands.h"
#include "TuneExport.h"
#include "TuneMerge.h"
#include "TuneOutput.h"

#include "control/ControllerKind.h"
#include "io/ParseList.h"
#include "model/Format.h"
#include "plants/Plant.h"

#include "Preset.h"

#include <QCommandLineParser>
#include <QElapsedTimer>

#include <atomic>
#include <chrono>
#include <csignal>
#include <optional>

namespace hsmc::app {

namespace {

std::atomic<bool> gInterrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void onInterrupt(int)
{
    gInterrupted.store(true);
}

int usage(const QString& message)
{
    Console::err("hsmc-cli tune: " + message + "\nTry 'hsmc-cli tune --help'.\n");
    return kExitUsage;
}

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

const char* kHelp =
    "Usage: hsmc-cli tune [options] --out DIR\n\n"
    "Tunes the gains of HRSMC, HRFSMC or both with an optimiser (pagmo2) on the nominal case or\n"
    "robustly over N random draws (each draw: every nominal plant parameter but g off by up to ±10 %,\n"
    "or the --vary ranges, and its own disturbance sequence). Every candidate respects the theory:\n"
    "slopes c_i below their bounds\n"
    "c_i0 (hsmc-cli bounds), lambda1 on the preset's side of the weight where the law turns\n"
    "singular (with a 2 % margin), gains ≥ 0, fuzzy peaks ordered and centres ≥ 0.\n\n"
    "Writes into DIR: tuned.json (a preset with the tuned gains), evaluations.csv (every evaluation:\n"
    "its parameters, cost and metrics), pareto.csv (nsga2: the non-dominated evaluations),\n"
    "pareto/point-NNN.json (nsga2: a preset per point of the front, named in pareto.csv's column\n"
    "preset), convergence.png/.svg (the best cost so far), pareto.png/.svg (nsga2: the front) and\n"
    "report.md (the tuned gains against the paper's on the same cost, over the tuning draws and over\n"
    "held-out draws of another seed, at least 16). The held-out rows are measured by the study runner\n"
    "on the Monte-Carlo study files heldout-paper.json and heldout-tuned.json (and heldout-preset.json\n"
    "when the preset's gains are not the paper's), written beside the report: 'hsmc-cli study\n"
    "DIR/heldout-tuned.json --out OUT' reruns a row; a cost with iae_x1 or u2, which a study does not\n"
    "report, is measured by the tuner over the same draws, and the report says so. Progress goes to\n"
    "standard error; Ctrl+C stops the tuning and writes the best found so far.\n\n"
    "Free parameters: c1.., lambda1.., k, eta, dbar1.., k1, s_scale, p1..p7, y1..y7 (one peak at a\n"
    "time, between its neighbours), or peaks (all seven, encoded as p1 and six gaps ≥ 0.02).\n"
    "Cost metrics: settling_time (s; never settled counts as the run's duration), iae (Σ ∫|position|),\n"
    "iae_x1 (∫|x1| alone), peak_u, u2 (∫u²), chattering (Σ|Δu|/T); fail=W sets the penalty of a run\n"
    "that falls, diverges or turns singular (default 10000, times 2 − t_end/T).\n\n"
    "Both controllers: --controller both tunes HRSMC and HRFSMC together with shared surfaces. A\n"
    "candidate is one set of the parameters both read (c_i, lambda_i, k, dbar_i), which both lanes\n"
    "take, plus each one's own switching parameters when free (eta for HRSMC; k1, s_scale, the fuzzy\n"
    "peaks and centres for HRFSMC). Every draw runs the two lanes side by side on the same draw and\n"
    "disturbance. The cost of a candidate is the mean of the two lanes' costs, each aggregated over\n"
    "the draws first, so a fall in either lane brings its penalty; nsga2's objectives are combined\n"
    "the same way. tuned.json holds both lanes with the shared surfaces.\n\n"
    "Restarts: independent tunings of one problem with different --seed (or --algorithm), each into\n"
    "its own folder (on a cluster: --seed $SLURM_ARRAY_TASK_ID --out DIR/restarts/$SLURM_ARRAY_TASK_ID);\n"
    "'hsmc-cli tune merge DIR/restarts/* --out DIR' keeps the best restart's tuned.json and the\n"
    "non-dominated points of their fronts (see 'hsmc-cli tune merge --help'); as a Slurm job array:\n"
    "'hsmc-cli tune --slurm --help'.\n\n"
    "Pareto points: 'hsmc-cli tune export DIR --point I --out FILE' writes the preset of point I of\n"
    "DIR/pareto.csv (see 'hsmc-cli tune export --help').\n\n"
    "Exit codes: 0 success (also after Ctrl+C, with the best so far), 1 a file could not be written,\n"
    "2 bad input (nothing written).\n";

struct Options {
    QCommandLineOption preset{"preset", "Start from this preset (default: the lab's default preset).", "FILE"};
    QCommandLineOption plant{
        "plant",
        QString::fromStdString("Start from the paper's case of this plant: one of " + core::plantIdList() + "."), "P"};
    QCommandLineOption controller{"controller",
                                  "hrsmc, hrfsmc, lqr, smc, super-twisting (default hrfsmc; a controller the "
                                  "scenario has no lane of takes over its first lane) or both (HRSMC and HRFSMC "
                                  "with shared surfaces).",
                                  "C", "hrfsmc"};
    QCommandLineOption free{"free",
                            "Free parameters NAME[:LO:HI],… (default: the slopes, lambda1, k and k1 for "
                            "HRFSMC, eta for HRSMC, eta and k1 for both; LQR lqr_q1..lqr_q2n; SMC smc_k, "
                            "smc_phi; super-twisting st_k1, st_k2).",
                            "LIST"};
    QCommandLineOption cost{"cost",
                            "Cost NAME=WEIGHT,… (default iae=1,chattering=0.001; nsga2: "
                            "settling_time=1,chattering=1, one objective each).",
                            "LIST"};
    QCommandLineOption robust{"robust", "Tune over N random draws (default 0: the nominal case).", "N", "0"};
    QCommandLineOption vary{"vary",
                            "What the draws vary, uniformly: NAME:LO:HI,… over the study variables (err.<parameter>, "
                            "x0.<j>, amplitude, fric.v<i>, lag, …; default: err.<every parameter but g>:-0.1:0.1).",
                            "LIST"};
    QCommandLineOption aggregate{"aggregate", "Over the draws: mean (default), worst or qNN (e.g. q90).", "A", "mean"};
    QCommandLineOption algorithm{"algorithm", "cmaes (default), xnes, de, sade, pso, sga or nsga2.", "A", "cmaes"};
    QCommandLineOption budget{"budget", "Evaluations at most (default 200).", "N", "200"};
    QCommandLineOption seed{"seed", "Seed of the optimiser and of the draws (default 1).", "S", "1"};
    QCommandLineOption threads{"threads", "Worker threads (default 0: one per core).", "N", "0"};
    QCommandLineOption duration{"duration", "Length of each run in s (default: the preset's).", "S"};
    QCommandLineOption out{"out", "Output directory.", "DIR"};
};

std::optional<std::vector<core::FreeRequest>> parseFree(const QString& text, QString& error)
{
    std::vector<core::FreeRequest> out;
    for (const QString& item : text.split(',')) {
        const QStringList parts = item.split(':');
        if (parts[0].isEmpty() || (parts.size() != 1 && parts.size() != 3)) {
            error = "--free: '" + item + "' is not NAME or NAME:LO:HI";
            return std::nullopt;
        }
        core::FreeRequest r{parts[0].toStdString(), std::nullopt, std::nullopt};
        if (parts.size() == 3) {
            r.lo = OptionValues::number(parts[1]);
            r.hi = OptionValues::number(parts[2]);
            if (!r.lo || !r.hi) {
                error = "--free: the range of '" + item + "' needs two finite numbers LO:HI";
                return std::nullopt;
            }
        }
        out.push_back(std::move(r));
    }
    return out;
}

std::optional<std::vector<core::RandomVariable>> parseVary(const QString& text, QString& error)
{
    std::vector<core::RandomVariable> out;
    for (const QString& item : text.split(',')) {
        const QStringList parts = item.split(':');
        const auto lo = parts.size() == 3 ? OptionValues::number(parts[1]) : std::nullopt;
        const auto hi = parts.size() == 3 ? OptionValues::number(parts[2]) : std::nullopt;
        if (parts[0].isEmpty() || !lo || !hi) {
            error = "--vary: '" + item + "' is not NAME:LO:HI with two finite numbers";
            return std::nullopt;
        }
        out.push_back({parts[0].toStdString(), core::DistributionKind::Uniform, *lo, *hi});
    }
    return out;
}

std::optional<core::CostSpec> parseCost(const QString& text, QString& error)
{
    std::string why;
    const auto list = core::parseAssignments(text.toStdString(), why);
    if (!list) {
        error = "--cost: " + qs(why);
        return std::nullopt;
    }
    core::CostSpec c;
    for (const auto& [name, weight] : *list) {
        if (name == "fail") {
            if (!(weight > 0.0)) {
                error = "--cost: the penalty fail must be > 0";
                return std::nullopt;
            }
            c.penalty = weight;
            continue;
        }
        const auto m = core::tuneMetricFromId(name);
        if (!m) {
            error = "--cost: unknown metric '" + qs(name) + "' (known: " + qs(core::tuneMetricIds()) + ", fail)";
            return std::nullopt;
        }
        for (const core::CostTerm& t : c.terms)
            if (t.metric == *m) {
                error = "--cost: " + qs(name) + " is given twice";
                return std::nullopt;
            }
        if (!(weight > 0.0)) {
            error = "--cost: the weight of " + qs(name) + " must be > 0";
            return std::nullopt;
        }
        c.terms.push_back({*m, weight});
    }
    return c;
}

std::optional<TuneRun> parse(const QCommandLineParser& p, const Options& o, QString& error)
{
    TuneRun run;
    core::TuneSetup& t = run.setup;
    if (p.isSet(o.preset) && p.isSet(o.plant)) {
        error = "--plant and --preset together: the preset names its plant";
        return std::nullopt;
    }
    if (p.isSet(o.plant)) {
        try {
            t.base = core::Scenario::paper(p.value(o.plant).toStdString());
        } catch (const std::invalid_argument& e) {
            error = "--plant: " + QString::fromUtf8(e.what());
            return std::nullopt;
        }
    } else {
        const QString path = p.isSet(o.preset) ? p.value(o.preset) : io::defaultPresetPath();
        const auto loaded = io::loadPreset(path);
        if (!loaded.ok()) {
            error = "--preset " + path + ": " + loaded.error;
            return std::nullopt;
        }
        if (!loaded.events.empty())
            Console::err("hsmc-cli tune: note: the preset's events are left out of the tuning runs\n");
        t.base = *loaded.scenario;
    }
    run.controller = p.value(o.controller);
    const bool both = run.controller == "both";
    if (!both && !core::findControllerKind(run.controller.toStdString())) {
        error = "--controller: '" + run.controller +
                "' is not a controller (known: " + QString::fromStdString(core::controllerIdList()) + " or both)";
        return std::nullopt;
    }
    // As hsmc-cli run: a controller the scenario has no lane of takes over the first lane.
    if (!both && !core::findLane(t.base, run.controller.toStdString()))
        t.base.lanes.front().controller = run.controller.toStdString();
    const auto lane = core::findLane(t.base, both ? "hrsmc" : run.controller.toStdString());
    const auto second = both ? core::findLane(t.base, "hrfsmc") : std::nullopt;
    if (!lane || (both && !second)) {
        error = "--controller: the scenario has no " + (both ? QString(!lane ? "hrsmc" : "hrfsmc") : run.controller) +
                " lane";
        return std::nullopt;
    }
    t.lane = *lane;
    t.sharedLane = second;
    if (p.isSet(o.duration)) {
        const auto d = OptionValues::number(p.value(o.duration));
        if (!d || *d <= 0.0) {
            error = "--duration: '" + p.value(o.duration) + "' is not a number of seconds > 0";
            return std::nullopt;
        }
        t.base.duration = *d;
    }
    const auto algorithm = core::tuneAlgorithmFromString(p.value(o.algorithm).toStdString());
    if (!algorithm) {
        error = "--algorithm: '" + p.value(o.algorithm) + "' is not one of " + qs(core::tuneAlgorithmIds());
        return std::nullopt;
    }
    t.algorithm = *algorithm;
    const int n = t.base.lanes[t.lane].params.n;
    QString freeText = p.value(o.free);
    if (!p.isSet(o.free)) {
        QStringList names;
        if (run.controller == "lqr") {
            for (int j = 1; j <= 2 * n; ++j) names << QString("lqr_q%1").arg(j);
        } else if (run.controller == "smc") {
            names << "smc_k"
                  << "smc_phi";
        } else if (run.controller == "super-twisting") {
            names << "st_k1"
                  << "st_k2";
        } else {
            for (int i = 1; i <= n; ++i) names << QString("c%1").arg(i);
            names << "lambda1"
                  << "k";
            if (run.controller != "hrfsmc") names << "eta";
            if (run.controller != "hrsmc") names << "k1";
        }
        freeText = names.join(',');
    }
    const auto free = parseFree(freeText, error);
    if (!free) return std::nullopt;
    t.free = *free;
    const bool multi = t.algorithm == core::TuneAlgorithm::Nsga2;
    const QString costText =
        p.isSet(o.cost) ? p.value(o.cost) : (multi ? "settling_time=1,chattering=1" : "iae=1,chattering=0.001");
    const auto cost = parseCost(costText, error);
    if (!cost) return std::nullopt;
    t.cost = *cost;
    const auto over = core::aggregateFromString(p.value(o.aggregate).toStdString());
    if (!over) {
        error = "--aggregate: '" + p.value(o.aggregate) + "' is not mean, worst or qNN (0 < NN < 100)";
        return std::nullopt;
    }
    t.cost.over = *over;
    const auto robust = OptionValues::whole(p.value(o.robust), 0, 100000);
    const auto budget = OptionValues::whole(p.value(o.budget), 1, 10000000);
    const auto seed = OptionValues::unsignedWhole(p.value(o.seed));
    const auto threads = OptionValues::whole(p.value(o.threads), 0, 1024);
    if (!robust) error = "--robust: '" + p.value(o.robust) + "' is not a whole number of draws 0 … 100000";
    if (!budget) error = "--budget: '" + p.value(o.budget) + "' is not a whole number of evaluations ≥ 1";
    if (!seed) error = "--seed: '" + p.value(o.seed) + "' is not a whole number ≥ 0";
    if (!threads) error = "--threads: '" + p.value(o.threads) + "' is not a whole number 0 … 1024";
    if (!error.isEmpty()) return std::nullopt;
    t.robust = static_cast<std::size_t>(*robust);
    t.budget = static_cast<std::size_t>(*budget);
    t.seed = *seed;
    t.threads = static_cast<int>(*threads);
    if (t.robust == 0 && p.isSet(o.aggregate))
        Console::err("hsmc-cli tune: note: --aggregate has no effect on the nominal case (--robust 0)\n");
    if (p.isSet(o.vary)) {
        if (t.robust == 0) {
            error = "--vary needs --robust N (the number of draws)";
            return std::nullopt;
        }
        const auto vary = parseVary(p.value(o.vary), error);
        if (!vary) return std::nullopt;
        t.random = *vary;
    }
    if (auto why = core::validate(t)) {
        error = qs(*why);
        return std::nullopt;
    }
    // The search box, checked now so that a bad range is refused before anything runs.
    core::Scenario lone = t.base;
    lone.lanes.clear();
    std::vector<std::size_t> loneLanes;
    for (const std::size_t l : core::tunedLanes(t)) {
        loneLanes.push_back(lone.lanes.size());
        lone.lanes.push_back(t.base.lanes[l]);
    }
    auto space = core::TuneSpace::make(lone, loneLanes, t.free);
    if (auto* why = std::get_if<std::string>(&space)) {
        error = "--free: " + qs(*why);
        return std::nullopt;
    }
    if (t.robust > 0) {
        const core::StudySpec draws =
            core::drawStudy(lone, t.random.empty() ? core::defaultDraws(lone) : t.random, t.robust, t.seed);
        if (auto why = core::validate(draws)) {
            error = "--vary: " + qs(*why);
            return std::nullopt;
        }
    }
    return run;
}

}  // namespace

bool wantsTune(const QStringList& args)
{
    return !args.isEmpty() && args.first() == QLatin1String("tune");
}

int cmdTune(const QStringList& args)
{
    // "merge" combines restarts (TuneMerge.h); tune itself takes no positional argument.
    if (!args.isEmpty() && args.first() == QLatin1String("merge")) return TuneMerge::run(args.mid(1));
    if (!args.isEmpty() && args.first() == QLatin1String("export")) return TuneExport::run(args.mid(1));
    if (wantsSlurm(args)) return cmdTuneSlurm(args);
    QCommandLineParser p;
    p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const Options o;
    p.addOptions({o.preset, o.plant, o.controller, o.free, o.cost, o.robust, o.vary, o.aggregate, o.algorithm, o.budget,
                  o.seed, o.threads, o.duration, o.out});
    const QCommandLineOption help{{"h", "help"}, "Show this help."};
    p.addOption(help);
    if (!p.parse(QStringList{"hsmc-cli tune"} + args)) return usage(p.errorText());
    if (p.isSet(help)) {
        const QString options = p.helpText();
        return Console::out(QString(kHelp) + '\n' + options.mid(std::max<qsizetype>(0, options.indexOf("Options:"))))
                   ? kExitOk
                   : kExitIo;
    }
    if (!p.positionalArguments().isEmpty()) return usage("unexpected argument '" + p.positionalArguments()[0] + "'");
    if (!p.isSet(o.out) || p.value(o.out).isEmpty()) return usage("--out DIR is required");
    QString error;
    auto run = parse(p, o, error);
    if (!run) return usage(error);

    gInterrupted.store(false);
    const auto previous = std::signal(SIGINT, onInterrupt);
    core::TuneHooks hooks;
    hooks.cancel = &gInterrupted;
    // A line after the first batch, then at every 5 % of the budget.
    std::size_t lastStep = 0;
    bool first = true;
    hooks.progress = [&](std::size_t done, std::size_t budget, double best) {
        const std::size_t step = 20 * done / std::max<std::size_t>(budget, 1);
        if (!first && step == lastStep) return;
        first = false;
        lastStep = step;
        Console::err(
            QString("hsmc-cli tune: %1/%2 evaluations, best cost %3\n").arg(done).arg(budget).arg(best, 0, 'g', 6));
    };
    QElapsedTimer timer;
    timer.start();
    auto outcome = core::tune(run->setup, hooks);
    run->wallSeconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    std::signal(SIGINT, previous);
    if (auto* why = std::get_if<std::string>(&outcome)) {
        Console::err("hsmc-cli tune: " + qs(*why) + '\n');
        return gInterrupted.load() ? kExitOk : kExitUsage;
    }
    run->result = std::get<core::TuneResult>(std::move(outcome));
    if (run->result.cancelled)
        Console::err(QString("hsmc-cli tune: stopped after %1 evaluations; writing the best so far\n")
                         .arg(run->result.evaluations.size()));
    if (!writeTuneOutputs(p.value(o.out), *run, &error)) {
        Console::err("hsmc-cli tune: " + error + '\n');
        return kExitIo;
    }
    const core::TuneEvaluation& best = run->result.evaluations[run->result.best];
    QString summary = QString("tuned in %1 s (%2 evaluations): cost %3;")
                          .arg(run->wallSeconds, 0, 'f', 2)
                          .arg(run->result.evaluations.size())
                          .arg(best.cost.cost, 0, 'g', 6);
    for (std::size_t i = 0; i < run->result.parameters.size(); ++i)
        summary += QString(" %1 = %2").arg(qs(run->result.parameters[i])).arg(best.values[i], 0, 'g', 6);
    return Console::out(summary + "\nwritten to " + p.value(o.out) + '\n') ? kExitOk : kExitIo;
}

}  // namespace hsmc::app
