// SPDX-License-Identifier: MIT
#include "CliCommands.h"

#include "QtText.h"

#include "CompareCommand.h"
#include "Console.h"
#include "FuzzyCommand.h"
#include "OptionValues.h"
#include "Reproduce.h"
#include "RunRequest.h"
#include "StudyCommand.h"
#include "TraceRun.h"
#include "TuneCommand.h"

#include "batch/RunAndMeasure.h"
#include "control/ControllerKind.h"
#include "io/Csv.h"
#include "io/ParseList.h"
#include "metrics/Metrics.h"
#include "sim/Scenario.h"

#include "Preset.h"
#include "RunBudget.h"
#include "SafeFile.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>

namespace hsmc::app {

namespace {

int usageError(const QString& message)
{
    Console::err("hsmc-cli: " + message + "\nTry 'hsmc-cli --help'.\n");
    return kExitUsage;
}

using io::qs;

const char* kOverview =
    "HSMC Lab's headless tool: runs the Pendubot or the cart double inverted pendulum under HRSMC or\n"
    "HRFSMC exactly as the lab does, writes the trace as CSV and prints the metrics.\n\n"
    "Commands:\n"
    "  run      simulate one controller on one plant (defaults: the paper's case)\n"
    "  bounds   print each slope bound c_i0 (the lab's Help ▸ Method, slope bounds) and whether the\n"
    "           gains respect it\n"
    "  presets  list the built-in presets (use them with --preset :/presets/NAME.json)\n"
    "  reproduce  run the paper's cases; write its figures (PNG, SVG), the traces and a report\n"
    "           judging each claim of the paper (--out DIR [--short | --duration-scale X])\n"
    "  compare  run one scenario under every controller; write the metrics table (Markdown, CSV) and\n"
    "           figures of each position and u, all overlaid (--out DIR [--plant P | --preset FILE])\n"
    "  fuzzy    export HRFSMC's fuzzy gain as a MATLAB .fis or fuzzylite .fll file, or import one\n"
    "  study    run a robustness study (a grid of one or two parameters, or Monte-Carlo draws) and\n"
    "           write every cell's metrics, a summary with statistics and the maps (--out DIR)\n"
    "  tune     tune a controller's gains with an optimiser, on the nominal case or over random draws\n"
    "           (--out DIR: the tuned preset, every evaluation and a report)\n\n"
    "Run 'hsmc-cli <command> --help' for a command's options.\n"
    "Exit codes: 0 success, 1 a file (or standard output) could not be written, 2 bad input or a\n"
    "run over its budget (nothing written), 3 the run diverged, the plant fell (a link or the cart\n"
    "left its envelope) or the control law became singular (the trace up to then is written), 130 a\n"
    "study stopped by Ctrl+C (the cells done are kept; the same command continues).";

QString fixed(double v, int decimals = 4)
{
    if (std::isnan(v)) return QStringLiteral("—");
    return QString::number(v, 'f', decimals);
}

// A settling time: NaN means the state never settled (still outside its band at the end, or the
// run stopped), never the run's length.
QString settling(double v)
{
    return std::isnan(v) ? QStringLiteral("not settled") : QString::number(v, 'f', 3);
}

void printMetrics(QTextStream& out, const core::Plant& plant, const core::Metrics& m)
{
    out << "state                                          settling [s]   overshoot        IAE\n";
    for (int j = 0; j < plant.states(); ++j) {
        const QString name = QString::fromStdString(plant.stateName(j));
        const QString unit = QString::fromStdString(plant.stateUnit(j));
        out << "  " << name.leftJustified(45, ' ', true) << settling(m.settlingTime[j]).rightJustified(13) << "   "
            << (fixed(m.overshoot[j]) + " " + unit).leftJustified(14) << fixed(m.iae[j], 5).rightJustified(10) << '\n';
    }
    const QString u = qs(plant.inputUnit());
    const double all = m.settlingTimeAll();
    out << "settling time of the whole plant (positions)   " << settling(all) << (std::isnan(all) ? "" : " s") << '\n'
        << "peak |u|                                       " << fixed(m.peakAbsU) << ' ' << u << '\n'
        << "integral of u^2                                " << fixed(m.integralU2, 6) << ' ' << u << "²·s\n"
        << "chattering index (total variation of u per s)  " << fixed(m.chatteringIndex, 2) << ' ' << u << "/s\n"
        << "RMS of u over the last second                  " << fixed(m.rmsULastSecond) << ' ' << u << '\n'
        << "sign changes of u over the last second         " << m.signChangesLastSecond << '\n';
}

// What the true plant adds to the model, for the run's summary line.
QString describeTruePlant(const core::TruePlant& t)
{
    QStringList parts;
    for (const auto& [name, e] : t.error)
        if (e != 0.0) parts << QString("%1 %2%3%").arg(qs(name), e > 0 ? "+" : "").arg(100.0 * e, 0, 'g', 6);
    if (t.friction.on()) parts << "friction";
    if (t.uMax > 0.0) parts << QString("|u| ≤ %1").arg(t.uMax);
    if (t.actuationDelay > 0)
        parts << QString("actuation delay %1 sample%2").arg(t.actuationDelay).arg(t.actuationDelay == 1 ? "" : "s");
    if (t.lag > 0.0) parts << QString("lag %1 s").arg(t.lag);
    if (t.measurementDelay > 0)
        parts
            << QString("measurement delay %1 sample%2").arg(t.measurementDelay).arg(t.measurementDelay == 1 ? "" : "s");
    if (t.measurement == core::Measurement::Noise) parts << "measurement noise";
    if (t.measurement == core::Measurement::Quantised)
        parts << QString("encoders (%1 counts/rev, %2 counts/m)").arg(t.countsPerRev).arg(t.countsPerMetre);
    return parts.join(", ");
}

// Prints the notes of a parse; a refusal is a usage error.
template <typename Request>
std::optional<int> stopAfter(const Parsed<Request>& parsed)
{
    for (const QString& note : parsed.notes) Console::err("hsmc-cli: note: " + note + '\n');
    if (parsed.request) return std::nullopt;
    if (!parsed.help.isEmpty()) return Console::out(parsed.help) ? kExitOk : kExitIo;
    return usageError(parsed.error);
}

int cmdRun(const QStringList& args)
{
    auto parsed = parseRun(args);
    if (auto exit = stopAfter(parsed)) return *exit;
    RunRequest& request = *parsed.request;
    const core::Scenario& s = request.scenario;
    const core::EventLog& events = request.events;
    const io::RunBudget& budget = request.budget;
    const QString& ctl = request.controller;
    const std::size_t lane = request.lane;
    const bool truePlantColumns = !s.truePlant.ideal();
    const auto plantPtr = core::makePlant(s.plant, s.plantParams);
    const core::Plant& plant = *plantPtr;

    // Everything is valid: only now open the output, so bad input writes nothing.
    const bool toStdout = request.csv == "-";
    const auto out = toStdout ? std::make_unique<io::SafeFile>(1, QStringLiteral("standard output"))
                              : std::make_unique<io::SafeFile>(request.csv);
    out->setByteBudget(budget.maxBytes, budget.bytesHint);
    if (!out->open(QIODevice::WriteOnly)) {
        Console::err("hsmc-cli: " + out->errorString() + '\n');
        return kExitIo;
    }

    core::RunResult result;
    const bool written = runTraceCsv(s, events, lane, *out, &result);
    if (!written) {
        Console::err("hsmc-cli: " + out->errorString() + '\n');
        return kExitIo;
    }

    // The metrics go to standard output unless the CSV does; a failed write of them is exit 1.
    QString report;
    QTextStream r(&report);
    const auto& cp = s.lanes[lane].params;
    r << qs(plant.displayName()) << " under " << qs(core::controllerKind(ctl.toStdString()).displayName) << ": "
      << QString::number(result.tEnd, 'g', 6) << " s, Ts = " << s.sim.ts << " s, " << s.sim.substeps
      << (s.sim.integrator == core::Integrator::Rk4 ? " RK4 substeps" : " (controlled stepper)") << ", disturbance "
      << (s.sim.disturbance ? QString("±%1, seed %2").arg(s.sim.amplitude).arg(s.sim.seed) : QString("off"));
    if (ctl == "hrsmc" || ctl == "hrfsmc") r << ", mismatch term " << qs(core::toString(cp.mismatch));
    if (ctl == "hrfsmc") r << ", k1 = " << cp.fuzzy.k1 << ", S_scale = " << cp.sScale;
    if (ctl == "lqr") {
        QStringList q;
        for (int j = 0; j < 2 * cp.n; ++j) q << QString::number(cp.lqr.q[j]);
        r << ", Q = diag(" << q.join(", ") << "), R = " << cp.lqr.r;
    }
    if (ctl == "smc") r << ", K = " << cp.smc.k << ", phi = " << cp.smc.phi;
    if (ctl == "super-twisting") r << ", k1 = " << cp.twisting.k1 << ", k2 = " << cp.twisting.k2;
    r << '\n';
    if (truePlantColumns) r << "true plant: " << describeTruePlant(s.truePlant) << '\n';
    printMetrics(r, plant, result.lanes.at(0));
    r.flush();
    QString why;
    if (!Console::write(toStdout ? 2 : 1, report, &why)) {
        Console::err("hsmc-cli: the metrics were not printed: " + why + '\n');
        return kExitIo;
    }
    if (!result.finished()) {
        Console::err("hsmc-cli: the run stopped: " + qs(result.message) + '\n');
        return kExitDiverged;
    }
    return kExitOk;
}

int cmdBounds(const QStringList& args)
{
    auto parsed = parseBounds(args);
    if (auto exit = stopAfter(parsed)) return *exit;
    const core::Scenario* s = &*parsed.request;
    const auto plant = core::makePlant(s->plant, s->plantParams);
    const auto bounds = plant->slopeBounds();
    // The true plant's bounds (a preset's true plant, or --plant-error), when its parameters differ.
    const auto truth = core::makeTruePlant(plant, s->truePlant);
    const bool differs = truth != plant;
    const auto trueBounds = truth->slopeBounds();
    QString text;
    QTextStream out(&text);
    out << qs(plant->displayName()) << ": slope bounds c_i0 (eq. 4: 0 < c_i < c_i0)\n";
    bool allInside = true;
    for (int i = 0; i < plant->subsystems(); ++i) {
        const double c = s->lanes[0].params.c[i];
        const bool inside = c > 0.0 && c < bounds[i];
        allInside = allInside && inside;
        out << QString("  c%1 = %2   c%1_0 = %3   %4")
                   .arg(i + 1)
                   .arg(c, 0, 'g', 6)
                   .arg(bounds[i], 0, 'f', 3)
                   .arg(inside ? "within" : "OUTSIDE");
        if (differs)
            out << QString("   true plant: c%1_0 = %2   %3")
                       .arg(i + 1)
                       .arg(trueBounds[i], 0, 'f', 3)
                       .arg(c > 0.0 && c < trueBounds[i] ? "within" : "OUTSIDE");
        out << '\n';
    }
    if (const std::string_view note = plant->slopeBoundsNote(); !note.empty()) out << "  note: " << qs(note) << '\n';
    out << (allInside ? "all slopes are within their bounds\n" : "some slopes are outside their bounds\n");
    out.flush();
    return Console::out(text) ? kExitOk : kExitIo;
}

int cmdPresets(const QStringList& rest)
{
    if (!rest.isEmpty()) return usageError("presets takes no arguments");
    QString text;
    for (const QString& path : io::builtInPresets()) {
        const auto loaded = io::loadPreset(path);
        text += path + (path == io::defaultPresetPath() ? "  (default)" : "") + '\n';
        if (!loaded.ok()) text += "    cannot be read: " + loaded.error + '\n';
    }
    return Console::out(text) ? kExitOk : kExitIo;
}

}  // namespace

int runCli(const QStringList& args)
{
    const QString usage = QStringLiteral("Usage: hsmc-cli <command> [options]\n\n") + kOverview + '\n';
    if (args.isEmpty()) {
        // No command is a mistake: the usage is the error message, on standard error.
        Console::err(usage);
        return kExitUsage;
    }
    if (args.first() == "-h" || args.first() == "--help" || args.first() == "help")
        return Console::out(usage) ? kExitOk : kExitIo;
    if (args.first() == "-v" || args.first() == "--version")
        return Console::out("hsmc-cli " + QCoreApplication::applicationVersion() + '\n') ? kExitOk : kExitIo;
    const QString command = args.first();
    const QStringList rest = args.mid(1);
    if (command == "run") return cmdRun(rest);
    if (command == "bounds") return cmdBounds(rest);
    if (command == "reproduce") return cmdReproduce(rest);
    if (command == "compare") return cmdCompare(rest);
    if (command == "presets") return cmdPresets(rest);
    if (command == "fuzzy") return cmdFuzzy(rest);
    if (command == "study") return cmdStudy(rest);
    if (command == "tune") return cmdTune(rest);
    return usageError("unknown command '" + command +
                      "' (known: run, bounds, presets, reproduce, compare, fuzzy, study, tune)");
}

}  // namespace hsmc::app
