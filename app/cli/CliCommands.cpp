// SPDX-License-Identifier: MIT
#include "CliCommands.h"

#include "Console.h"
#include "DeviceStreamBuf.h"
#include "FuzzyCommand.h"
#include "OptionValues.h"
#include "Reproduce.h"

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

QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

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
    "  fuzzy    export HRFSMC's fuzzy gain as a MATLAB .fis or fuzzylite .fll file, or import one\n\n"
    "Run 'hsmc-cli <command> --help' for a command's options.\n"
    "Exit codes: 0 success, 1 a file (or standard output) could not be written, 2 bad input or a\n"
    "run over its budget (nothing written), 3 the run diverged, the plant fell (a link or the cart\n"
    "left its envelope) or the control law became singular (the trace up to then is written).";

// Options shared by every command that builds a scenario.
struct ScenarioOptions {
    QCommandLineOption preset{
        "preset", "Start from a preset file (or a built-in :/presets/NAME.json); other options override it.", "FILE"};
    QCommandLineOption plant{"plant", "pendubot (default) or cart-double-pendulum.", "P", "pendubot"};
    QCommandLineOption gains{
        "gains", "Gains, e.g. c1=5.8,lambda1=1.8,k=3.7,eta=1.4,dbar1=0.2 (also k1, s_scale, p1..p7, y1..y7).", "LIST"};
};

QString optionName(const QCommandLineOption& o)
{
    return "--" + o.names().first();
}

std::optional<double> number(const QCommandLineParser& p, const QCommandLineOption& o, QString& error)
{
    if (!p.isSet(o)) return std::nullopt;
    const auto v = OptionValues::number(p.value(o));
    if (!v) error = optionName(o) + ": '" + p.value(o) + "' is not a finite number";
    return v;
}

// Applies --gains to every lane's parameters (the one that runs uses its own). Each name once,
// spelled as the parameter list spells it (c1, not c01).
bool applyGains(core::Scenario& s, const QString& text, QString& error)
{
    std::string why;
    const auto assignments = core::parseAssignments(text.toStdString(), why);
    if (!assignments) {
        error = "--gains: " + qs(why);
        return false;
    }
    const int n = s.lanes.front().params.n;
    const auto names = core::parameterNames(n);
    std::set<std::string> seen;
    for (const auto& [name, value] : *assignments) {
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            QStringList known;
            for (const auto& k : names) known << qs(k);
            error = QString("--gains: unknown controller parameter '%1' (known: %2)")
                        .arg(qs(name), known.join(QStringLiteral(", ")));
            return false;
        }
        if (!seen.insert(name).second) {
            error = QString("--gains: '%1' is given twice; give each parameter once").arg(qs(name));
            return false;
        }
        for (core::Lane& lane : s.lanes) {
            if (auto refused = core::setParameter(lane.params, name, value)) {
                error = "--gains: " + qs(*refused);
                return false;
            }
        }
    }
    return true;
}

// The scenario options start from: a preset when given (its events into *events when asked
// for), else the paper's case for --plant.
std::optional<core::Scenario> baseScenario(const QCommandLineParser& p, const ScenarioOptions& so, QString& error,
                                           core::EventLog* events = nullptr)
{
    if (p.isSet(so.preset)) {
        if (p.isSet(so.plant)) {
            error = "--plant and --preset together: the preset names its plant";
            return std::nullopt;
        }
        const QString path = p.value(so.preset);
        auto loaded = io::loadPreset(path);
        if (!loaded.ok()) {
            // A file's own trouble names the file already; a field's does not.
            error =
                loaded.error.contains(path) ? "--preset: " + loaded.error : "--preset " + path + ": " + loaded.error;
            return std::nullopt;
        }
        if (!loaded.note.isEmpty()) Console::err("hsmc-cli: note: " + path + ": " + loaded.note + '\n');
        // A preset's events (edits and kicks during the run) are applied by the run; a command
        // that only reads the starting scenario (bounds) has no use for them.
        if (events) *events = std::move(loaded.events);
        return loaded.scenario;
    }
    try {
        return core::Scenario::paper(p.value(so.plant).toStdString());
    } catch (const std::invalid_argument& e) {
        error = "--plant: " + QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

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

// Thrown from the row sink when the CSV can no longer be written: the run stops there.
struct WriteStopped {};

int cmdRun(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Simulate one controller on one plant and write its trace as CSV.\n"
        "Defaults are the paper's case for the plant (see the lab's help, page Conventions): its gains,\n"
        "x0, duration, Ts = 1 ms, 4 RK4 substeps, disturbance 0.1·(2r − 1) with seed 1.\n"
        "CSV columns: t,x1..x2n,u,s1..sn,Sn,S1..S(n-1),eta,u_eq,u_reach,u_switch,u_mismatch,d1..dn.\n"
        "Budgets: at most --max-samples rows (default 10000000) and --max-bytes of CSV (default 2G);\n"
        "a run over either is refused (exit 2 before it starts, exit 1 if the bytes run out midway).");
    p.addHelpOption();
    ScenarioOptions so;
    QCommandLineOption controller{"controller", "The lane to run: hrsmc or hrfsmc (required).", "C"};
    QCommandLineOption k1{"k1", "HRFSMC post-processing gain k1 > 0 (default 0.01).", "X"};
    QCommandLineOption sScale{
        "s-scale", "S_scale > 0: fuzzy input z = S_n / S_scale, and the sat boundary layer (default 1).", "X"};
    QCommandLineOption mismatch{"mismatch", "How D enters the law: sgn (default), sat or none.", "M"};
    QCommandLineOption ts{"ts", "Control sample period Ts in s (default 0.001), at most the duration.", "S"};
    QCommandLineOption substeps{"substeps", "RK4 steps per sample (default 4).", "N"};
    QCommandLineOption integrator{"integrator", "rk4 (default) or controlled (Cash–Karp 5(4), tolerance 1e-10).", "I"};
    QCommandLineOption duration{"duration", "Simulated time in s (default: the paper's, 5 s or 6 s).", "S"};
    QCommandLineOption seed{"seed", "Disturbance seed, a whole number ≥ 0 (default 1).", "N"};
    QCommandLineOption amplitude{"amplitude", "Disturbance amplitude A: d_i = A·(2r − 1) (default 0.1).", "A"};
    QCommandLineOption noDisturbance{"no-disturbance", "Run without the mismatched disturbance."};
    QCommandLineOption x0{"x0", "Initial state, 2n comma-separated values in controller coordinates.", "a,b,…"};
    QCommandLineOption csv{
        "csv", "Where to write the trace: a file, a device or FIFO, or - for standard output (required).", "FILE"};
    QCommandLineOption maxSamples{"max-samples", "Most rows the trace may have (default 10000000).", "N"};
    QCommandLineOption maxBytes{"max-bytes", "Most bytes the CSV may take, e.g. 500M or 8G (default 2G).", "N"};
    p.addOptions({so.preset, so.plant, controller, so.gains, k1, sScale, mismatch, ts, substeps, integrator, duration,
                  seed, amplitude, noDisturbance, x0, csv, maxSamples, maxBytes});
    if (!p.parse(QStringList{"hsmc-cli run"} + args)) return usageError(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (!p.positionalArguments().isEmpty())
        return usageError("unexpected argument '" + p.positionalArguments().first() + "'");
    if (!p.isSet(controller)) return usageError("--controller is required (hrsmc or hrfsmc)");
    const QString ctl = p.value(controller);
    if (!core::findControllerKind(ctl.toStdString()))
        return usageError("--controller: '" + ctl + "' is not a controller (known: " + qs(core::controllerIdList()) +
                          ")");
    if (!p.isSet(csv)) return usageError("--csv is required (a file name, or - for standard output)");

    io::RunBudget budget = io::RunBudget::cliTrace();
    if (p.isSet(maxSamples)) {
        const auto v = OptionValues::whole(p.value(maxSamples), 1, std::numeric_limits<long long>::max());
        if (!v) return usageError("--max-samples: '" + p.value(maxSamples) + "' is not a whole number ≥ 1");
        budget.maxSamples = static_cast<std::uint64_t>(*v);
    }
    if (p.isSet(maxBytes)) {
        const auto v = OptionValues::bytes(p.value(maxBytes));
        if (!v)
            return usageError("--max-bytes: '" + p.value(maxBytes) +
                              "' is not a byte count ≥ 1 (digits, optionally followed by K, M, G or T)");
        budget.maxBytes = *v;
    }

    QString error;
    core::EventLog events;
    auto scenario = baseScenario(p, so, error, &events);
    if (!scenario) return usageError(error);
    core::Scenario& s = *scenario;
    if (p.isSet(so.gains) && !applyGains(s, p.value(so.gains), error)) return usageError(error);

    auto setAll = [&](const QCommandLineOption& o, const char* name, double v) {
        for (core::Lane& lane : s.lanes)
            if (auto refused = core::setParameter(lane.params, name, v)) error = optionName(o) + ": " + qs(*refused);
    };
    if (auto v = number(p, k1, error)) setAll(k1, "k1", *v);
    if (auto v = number(p, sScale, error)) setAll(sScale, "s_scale", *v);
    if (!error.isEmpty()) return usageError(error);
    if (p.isSet(mismatch)) {
        const auto m = core::mismatchFromString(p.value(mismatch).toStdString());
        if (!m) return usageError("--mismatch: '" + p.value(mismatch) + "' is not sgn, sat or none");
        for (core::Lane& lane : s.lanes) lane.params.mismatch = *m;
    }
    if (auto v = number(p, ts, error)) s.sim.ts = *v;
    if (auto v = number(p, duration, error)) s.duration = *v;
    if (auto v = number(p, amplitude, error)) s.sim.amplitude = *v;
    if (!error.isEmpty()) return usageError(error);
    if (p.isSet(substeps)) {
        // The range is the core's (validate below); here only "a whole number".
        const auto v = OptionValues::whole(p.value(substeps), 1, std::numeric_limits<int>::max());
        if (!v) return usageError("--substeps: '" + p.value(substeps) + "' is not a whole number ≥ 1");
        s.sim.substeps = static_cast<int>(*v);
    }
    if (p.isSet(integrator)) {
        const QString name = p.value(integrator);
        if (name == "rk4")
            s.sim.integrator = core::Integrator::Rk4;
        else if (name == "controlled")
            s.sim.integrator = core::Integrator::Controlled;
        else
            return usageError("--integrator: '" + name + "' is not rk4 or controlled");
    }
    if (p.isSet(seed)) {
        const auto v = OptionValues::unsignedWhole(p.value(seed));
        if (!v) return usageError("--seed: '" + p.value(seed) + "' is not a whole number from 0 to 2^64 − 1");
        s.sim.seed = *v;
    }
    if (p.isSet(noDisturbance)) s.sim.disturbance = false;
    if (p.isSet(x0)) {
        std::string why;
        const auto values = core::parseNumberList(p.value(x0).toStdString(), why);
        if (!values) return usageError("--x0: " + qs(why));
        const auto plant = core::makePlant(s.plant);
        if (static_cast<int>(values->size()) != plant->states())
            return usageError(QString("--x0: the %1 has %2 states, got %3 values")
                                  .arg(qs(plant->displayName()))
                                  .arg(plant->states())
                                  .arg(values->size()));
        s.x0 = core::State{};
        for (std::size_t j = 0; j < values->size(); ++j) s.x0[j] = (*values)[j];
    }
    if (auto why = core::validate(s)) return usageError(qs(*why));
    const auto lane = core::findLane(s, ctl.toStdString());
    if (!lane) return usageError("--controller: the scenario has no " + ctl + " lane");
    const auto plantPtr = core::makePlant(s.plant, s.plantParams);
    const core::Plant& plant = *plantPtr;
    // The fewest bytes a row can take is "0," per column: a run that passes the byte budget even
    // then is refused before it starts; otherwise the budget is enforced while writing.
    const int columns = static_cast<int>(core::CsvWriter::columns(plant.subsystems()).size());
    if (auto why = budget.check(s, 2 * columns)) return usageError(*why);

    // Everything is valid: only now open the output, so bad input writes nothing.
    const bool toStdout = p.value(csv) == "-";
    const auto out = toStdout ? std::make_unique<io::SafeFile>(1, QStringLiteral("standard output"))
                              : std::make_unique<io::SafeFile>(p.value(csv));
    out->setByteBudget(budget.maxBytes, budget.bytesHint);
    if (!out->open(QIODevice::WriteOnly)) {
        Console::err("hsmc-cli: " + out->errorString() + '\n');
        return kExitIo;
    }

    core::RunResult result;
    bool stopped = false;
    {
        DeviceStreamBuf buf(*out);
        std::ostream os(&buf);
        core::CsvWriter writer(os, plant.subsystems());
        writer.writeHeader();
        core::RunOptions run;
        run.lanes = 1u << *lane;
        run.events = &events;
        run.sink = [&](std::uint64_t, std::span<const core::Sample> rows) {
            writer.writeRow(rows[0]);
            if (!buf.good()) throw WriteStopped{};  // not a std::exception: runAndMeasure lets it through
        };
        try {
            result = core::runAndMeasure(s, run);
        } catch (const WriteStopped&) {
            stopped = true;
        }
        os.flush();
        stopped = stopped || !buf.good();
    }
    if (stopped || !out->commit()) {
        Console::err("hsmc-cli: " + out->errorString() + '\n');
        return kExitIo;
    }

    // The metrics go to standard output unless the CSV does; a failed write of them is exit 1.
    QString report;
    QTextStream r(&report);
    const auto& cp = s.lanes[*lane].params;
    r << qs(plant.displayName()) << " under " << qs(core::controllerKind(ctl.toStdString()).displayName) << ": "
      << QString::number(result.tEnd, 'g', 6) << " s, Ts = " << s.sim.ts << " s, " << s.sim.substeps
      << (s.sim.integrator == core::Integrator::Rk4 ? " RK4 substeps" : " (controlled stepper)") << ", disturbance "
      << (s.sim.disturbance ? QString("±%1, seed %2").arg(s.sim.amplitude).arg(s.sim.seed) : QString("off"))
      << ", mismatch term " << qs(core::toString(cp.mismatch));
    if (ctl == "hrfsmc") r << ", k1 = " << cp.fuzzy.k1 << ", S_scale = " << cp.sScale;
    r << '\n';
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
    QCommandLineParser p;
    p.setApplicationDescription(
        "Print each slope bound c_i0 (eq. 4: 0 < c_i < c_i0; the lab's Help ▸ Method, slope bounds) and\n"
        "whether the gains respect it.");
    p.addHelpOption();
    ScenarioOptions so;
    p.addOptions({so.preset, so.plant, so.gains});
    if (!p.parse(QStringList{"hsmc-cli bounds"} + args)) return usageError(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (!p.positionalArguments().isEmpty())
        return usageError("unexpected argument '" + p.positionalArguments().first() + "'");
    QString error;
    auto s = baseScenario(p, so, error);
    if (!s) return usageError(error);
    if (p.isSet(so.gains) && !applyGains(*s, p.value(so.gains), error)) return usageError(error);
    const auto plant = core::makePlant(s->plant, s->plantParams);
    const auto bounds = plant->slopeBounds();
    QString text;
    QTextStream out(&text);
    out << qs(plant->displayName()) << ": slope bounds c_i0 (eq. 4: 0 < c_i < c_i0)\n";
    bool allInside = true;
    for (int i = 0; i < plant->subsystems(); ++i) {
        const double c = s->lanes[0].params.c[i];
        const bool inside = c > 0.0 && c < bounds[i];
        allInside = allInside && inside;
        out << QString("  c%1 = %2   c%1_0 = %3   %4\n")
                   .arg(i + 1)
                   .arg(c, 0, 'g', 6)
                   .arg(bounds[i], 0, 'f', 3)
                   .arg(inside ? "within" : "OUTSIDE");
    }
    if (plant->id() == "cart-double-pendulum")
        out << "  note: c3_0 uses the paper's printed formula; the derivation suggests /4 for its last /2 (13.08)\n";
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
    if (command == "presets") return cmdPresets(rest);
    if (command == "fuzzy") return cmdFuzzy(rest);
    return usageError("unknown command '" + command + "' (known: run, bounds, presets, reproduce, fuzzy)");
}

}  // namespace hsmc::app
