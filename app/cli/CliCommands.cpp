#include "CliCommands.h"

#include "DeviceStreamBuf.h"
#include "Reproduce.h"

#include "io/Csv.h"
#include "io/ParseList.h"
#include "metrics/Metrics.h"
#include "sim/Scenario.h"

#include "Preset.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QSaveFile>
#include <QTextStream>

#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>

namespace hsmc::app {

namespace {

QTextStream& err()
{
    static QTextStream s(stderr);
    return s;
}

int usageError(const QString& message)
{
    err() << "hsmc-cli: " << message << '\n' << "Try 'hsmc-cli --help'.\n";
    err().flush();
    return kExitUsage;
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
    "Exit codes: 0 success, 1 a file could not be written, 2 bad input (nothing written),\n"
    "3 the run diverged or its control law became singular (the trace up to then is written).";

// Options shared by every command that builds a scenario.
struct ScenarioOptions {
    QCommandLineOption preset{
        "preset", "Start from a preset file (or a built-in :/presets/NAME.json); other options override it.", "FILE"};
    QCommandLineOption plant{"plant", "pendubot (default) or cart-double-pendulum.", "P", "pendubot"};
    QCommandLineOption gains{
        "gains", "Gains, e.g. c1=5.8,lambda1=1.8,k=3.7,eta=1.4,dbar1=0.2 (also k1, s_scale, p1..p7, y1..y7).", "LIST"};
};

std::optional<double> number(const QCommandLineParser& p, const QCommandLineOption& o, QString& error)
{
    if (!p.isSet(o)) return std::nullopt;
    const QString text = p.value(o);
    const auto v = core::parseNumber(text.toStdString());
    if (!v) error = "--" + o.names().first() + ": '" + text + "' is not a finite number";
    return v;
}

// Applies --gains to both controllers' parameters (the one that runs uses its own).
bool applyGains(core::Scenario& s, const QString& text, QString& error)
{
    std::string why;
    const auto assignments = core::parseAssignments(text.toStdString(), why);
    if (!assignments) {
        error = "--gains: " + QString::fromStdString(why);
        return false;
    }
    for (const auto& [name, value] : *assignments) {
        for (auto* params : {&s.lanes[0].params, &s.lanes[1].params}) {
            if (auto refused = core::setParameter(*params, name, value)) {
                error = "--gains: " + QString::fromStdString(*refused);
                return false;
            }
        }
    }
    return true;
}

// The scenario options start from: a preset when given, else the paper's case for --plant.
std::optional<core::Scenario> baseScenario(const QCommandLineParser& p, const ScenarioOptions& so, QString& error)
{
    if (p.isSet(so.preset)) {
        if (p.isSet(so.plant)) {
            error = "--plant and --preset together: the preset names its plant";
            return std::nullopt;
        }
        auto loaded = io::loadPreset(p.value(so.preset));
        if (!loaded.ok()) error = "--preset " + p.value(so.preset) + ": " + loaded.error;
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

void printMetrics(QTextStream& out, const core::Plant& plant, const core::Metrics& m)
{
    out << "state                                          settling [s]   overshoot        IAE\n";
    for (int j = 0; j < plant.states(); ++j) {
        const QString name = QString::fromStdString(plant.stateName(j));
        const QString unit = QString::fromStdString(plant.stateUnit(j));
        out << "  " << name.leftJustified(45, ' ', true) << fixed(m.settlingTime[j], 3).rightJustified(13) << "   "
            << (fixed(m.overshoot[j]) + " " + unit).leftJustified(14) << fixed(m.iae[j], 5).rightJustified(10) << '\n';
    }
    const QString u = QString::fromUtf8(plant.inputUnit().data(), static_cast<qsizetype>(plant.inputUnit().size()));
    out << "settling time of the whole plant (positions)   " << fixed(m.settlingTimeAll(), 3) << " s\n"
        << "peak |u|                                       " << fixed(m.peakAbsU) << ' ' << u << '\n'
        << "integral of u^2                                " << fixed(m.integralU2, 6) << ' ' << u << "²·s\n"
        << "chattering index (total variation of u per s)  " << fixed(m.chatteringIndex, 2) << ' ' << u << "/s\n"
        << "RMS of u over the last second                  " << fixed(m.rmsULastSecond) << ' ' << u << '\n'
        << "sign changes of u over the last second         " << m.signChangesLastSecond << '\n';
}

int cmdRun(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Simulate one controller on one plant and write its trace as CSV.\n"
        "Defaults are the paper's case for the plant (see the lab's help, page Conventions): its gains,\n"
        "x0, duration, Ts = 1 ms, 4 RK4 substeps, disturbance 0.1·(2r − 1) with seed 1.\n"
        "CSV columns: t,x1..x2n,u,s1..sn,Sn,S1..S(n-1),eta,u_eq,u_reach,u_switch,u_mismatch,d1..dn.");
    p.addHelpOption();
    ScenarioOptions so;
    QCommandLineOption controller{"controller", "hrsmc or hrfsmc (required).", "C"};
    QCommandLineOption k1{"k1", "HRFSMC post-processing gain k1 > 0 (default 0.01).", "X"};
    QCommandLineOption sScale{
        "s-scale", "S_scale > 0: fuzzy input z = S_n / S_scale, and the sat boundary layer (default 1).", "X"};
    QCommandLineOption mismatch{"mismatch", "How D enters the law: sgn (default), sat or none.", "M"};
    QCommandLineOption ts{"ts", "Control sample period Ts in s (default 0.001).", "S"};
    QCommandLineOption substeps{"substeps", "RK4 steps per sample (default 4).", "N"};
    QCommandLineOption integrator{"integrator", "rk4 (default) or controlled (Cash–Karp 5(4), tolerance 1e-10).", "I"};
    QCommandLineOption duration{"duration", "Simulated time in s (default: the paper's, 5 s or 6 s).", "S"};
    QCommandLineOption seed{"seed", "Disturbance seed, a whole number ≥ 0 (default 1).", "N"};
    QCommandLineOption amplitude{"amplitude", "Disturbance amplitude A: d_i = A·(2r − 1) (default 0.1).", "A"};
    QCommandLineOption noDisturbance{"no-disturbance", "Run without the mismatched disturbance."};
    QCommandLineOption x0{"x0", "Initial state, 2n comma-separated values in controller coordinates.", "a,b,…"};
    QCommandLineOption csv{"csv", "Where to write the trace: a file, or - for standard output (required).", "FILE"};
    p.addOptions({so.preset, so.plant, controller, so.gains, k1, sScale, mismatch, ts, substeps, integrator, duration,
                  seed, amplitude, noDisturbance, x0, csv});
    if (!p.parse(QStringList{"hsmc-cli run"} + args)) return usageError(p.errorText());
    if (p.isSet("help")) {
        QTextStream(stdout) << p.helpText();
        return kExitOk;
    }
    if (!p.positionalArguments().isEmpty())
        return usageError("unexpected argument '" + p.positionalArguments().first() + "'");
    if (!p.isSet(controller)) return usageError("--controller is required (hrsmc or hrfsmc)");
    const QString ctl = p.value(controller);
    if (ctl != "hrsmc" && ctl != "hrfsmc") return usageError("--controller: '" + ctl + "' is not hrsmc or hrfsmc");
    if (!p.isSet(csv)) return usageError("--csv is required (a file name, or - for standard output)");

    QString error;
    auto scenario = baseScenario(p, so, error);
    if (!scenario) return usageError(error);
    core::Scenario& s = *scenario;
    if (p.isSet(so.gains) && !applyGains(s, p.value(so.gains), error)) return usageError(error);

    auto setBoth = [&](const char* name, double v) {
        for (auto* params : {&s.lanes[0].params, &s.lanes[1].params})
            if (auto refused = core::setParameter(*params, name, v)) error = QString::fromStdString(*refused);
    };
    if (auto v = number(p, k1, error)) setBoth("k1", *v);
    if (auto v = number(p, sScale, error)) setBoth("s_scale", *v);
    if (!error.isEmpty()) return usageError(error);
    if (p.isSet(mismatch)) {
        const auto m = core::mismatchFromString(p.value(mismatch).toStdString());
        if (!m) return usageError("--mismatch: '" + p.value(mismatch) + "' is not sgn, sat or none");
        s.lanes[0].params.mismatch = s.lanes[1].params.mismatch = *m;
    }
    if (auto v = number(p, ts, error)) s.sim.ts = *v;
    if (auto v = number(p, duration, error)) s.duration = *v;
    if (auto v = number(p, amplitude, error)) s.sim.amplitude = *v;
    if (!error.isEmpty()) return usageError(error);
    if (p.isSet(substeps)) {
        bool ok = false;
        const int nsub = p.value(substeps).toInt(&ok);
        if (!ok || nsub < 1) return usageError("--substeps: '" + p.value(substeps) + "' is not a whole number ≥ 1");
        s.sim.substeps = nsub;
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
        bool ok = false;
        const qulonglong v = p.value(seed).toULongLong(&ok);
        if (!ok) return usageError("--seed: '" + p.value(seed) + "' is not a whole number ≥ 0");
        s.sim.seed = v;
    }
    if (p.isSet(noDisturbance)) s.sim.disturbance = false;
    if (p.isSet(x0)) {
        std::string why;
        const auto values = core::parseNumberList(p.value(x0).toStdString(), why);
        if (!values) return usageError("--x0: " + QString::fromStdString(why));
        const auto plant = core::makePlant(s.plant);
        if (static_cast<int>(values->size()) != plant->states())
            return usageError(QString("--x0: the %1 has %2 states, got %3 values")
                                  .arg(QString::fromUtf8(plant->displayName().data()))
                                  .arg(plant->states())
                                  .arg(values->size()));
        s.x0 = core::State{};
        for (std::size_t j = 0; j < values->size(); ++j) s.x0[j] = (*values)[j];
    }
    if (s.duration > 1e6) return usageError("--duration: at most 1e6 s");
    if (auto why = core::validate(s)) return usageError(QString::fromStdString(*why));
    if (s.duration / s.sim.ts > 1e9) return usageError("--duration / --ts: more than 1e9 samples");

    // Everything is valid: only now open the output, so bad input writes nothing.
    const bool toStdout = p.value(csv) == "-";
    QFile stdoutFile;
    QSaveFile saveFile(p.value(csv));
    QIODevice* device = nullptr;
    if (toStdout) {
        if (!stdoutFile.open(stdout, QIODevice::WriteOnly)) return usageError("cannot write to standard output");
        device = &stdoutFile;
    } else {
        if (!saveFile.open(QIODevice::WriteOnly)) {
            err() << "hsmc-cli: cannot write " << p.value(csv) << ": " << saveFile.errorString() << '\n';
            return kExitIo;
        }
        device = &saveFile;
    }

    const auto lane = core::findLane(s, ctl.toStdString());
    if (!lane) return usageError("--controller: the scenario has no " + ctl + " lane");
    core::Simulator sim = core::makeSingle(s, *lane);
    const core::Plant& plant = sim.plant();
    core::MetricsAccumulator metrics(plant.states(), s.sim.ts);
    {
        DeviceStreamBuf buf(*device);
        std::ostream os(&buf);
        core::CsvWriter writer(os, plant.subsystems());
        writer.writeHeader();
        sim.run(s.duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
            writer.writeRow(rows[0]);
            metrics.add(rows[0]);
        });
        os.flush();
        if (!buf.good()) {
            err() << "hsmc-cli: writing the CSV failed: " << device->errorString() << '\n';
            return kExitIo;
        }
    }
    if (!toStdout && !saveFile.commit()) {
        err() << "hsmc-cli: cannot write " << p.value(csv) << ": " << saveFile.errorString() << '\n';
        return kExitIo;
    }
    if (toStdout) stdoutFile.flush();

    // The metrics go to stdout unless the CSV does.
    QFile reportFile;
    (void)reportFile.open(toStdout ? stderr : stdout, QIODevice::WriteOnly);
    QTextStream report(&reportFile);
    const auto& cp = sim.controller(0).params();
    report << plant.displayName().data() << " under " << sim.controller(0).displayName().data() << ": "
           << QString::number(sim.time() - s.sim.ts, 'g', 6) << " s, Ts = " << s.sim.ts << " s, " << s.sim.substeps
           << (s.sim.integrator == core::Integrator::Rk4 ? " RK4 substeps" : " (controlled stepper)")
           << ", disturbance "
           << (s.sim.disturbance ? QString("±%1, seed %2").arg(s.sim.amplitude).arg(s.sim.seed) : QString("off"))
           << ", mismatch term " << core::toString(cp.mismatch).data();
    if (ctl == "hrfsmc") report << ", k1 = " << cp.fuzzy.k1 << ", S_scale = " << cp.sScale;
    report << '\n';
    printMetrics(report, plant, metrics.result());
    report.flush();
    if (sim.status() != core::RunStatus::Running) {
        err() << "hsmc-cli: the run stopped: " << QString::fromStdString(sim.message()) << '\n';
        err().flush();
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
    if (p.isSet("help")) {
        QTextStream(stdout) << p.helpText();
        return kExitOk;
    }
    if (!p.positionalArguments().isEmpty())
        return usageError("unexpected argument '" + p.positionalArguments().first() + "'");
    QString error;
    auto s = baseScenario(p, so, error);
    if (!s) return usageError(error);
    if (p.isSet(so.gains) && !applyGains(*s, p.value(so.gains), error)) return usageError(error);
    const auto plant = core::makePlant(s->plant, s->plantParams);
    const auto bounds = plant->slopeBounds();
    QTextStream out(stdout);
    out << plant->displayName().data() << ": slope bounds c_i0 (eq. 4: 0 < c_i < c_i0)\n";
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
    return kExitOk;
}

}  // namespace

int runCli(const QStringList& args)
{
    if (args.isEmpty() || args.first() == "-h" || args.first() == "--help" || args.first() == "help") {
        QTextStream(stdout) << "Usage: hsmc-cli <command> [options]\n\n" << kOverview << '\n';
        return args.isEmpty() ? kExitUsage : kExitOk;
    }
    if (args.first() == "-v" || args.first() == "--version") {
        QTextStream(stdout) << "hsmc-cli " << QCoreApplication::applicationVersion() << '\n';
        return kExitOk;
    }
    const QString command = args.first();
    const QStringList rest = args.mid(1);
    if (command == "run") return cmdRun(rest);
    if (command == "bounds") return cmdBounds(rest);
    if (command == "reproduce") return cmdReproduce(rest);
    if (command == "presets") {
        if (!rest.isEmpty()) return usageError("presets takes no arguments");
        QTextStream out(stdout);
        for (const QString& path : io::builtInPresets()) {
            const auto loaded = io::loadPreset(path);
            out << path << (path == io::defaultPresetPath() ? "  (default)" : "") << '\n';
            if (!loaded.ok()) out << "    cannot be read: " << loaded.error << '\n';
        }
        return kExitOk;
    }
    return usageError("unknown command '" + command + "' (known: run, bounds, presets, reproduce, fuzzy)");
}

}  // namespace hsmc::app
