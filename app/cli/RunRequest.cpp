// SPDX-License-Identifier: MIT
#include "RunRequest.h"

#include "QtText.h"

#include "KickOption.h"
#include "OptionValues.h"
#include "TruePlantOptions.h"

#include "control/ControllerKind.h"
#include "io/CsvWriter.h"
#include "io/ParseList.h"
#include "plants/Plant.h"

#include <QCommandLineParser>

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hsmc::app {

namespace {

using io::qs;

// The --plant help lists the plants the registry knows, in menu order, so a new plant needs no edit here.
QString plantChoices()
{
    QStringList ids;
    for (const std::string& id : core::plantIds()) ids << QString::fromStdString(id);
    return "One of " + ids.join(", ") + " (default pendubot).";
}

// "pendubot: theta1, …, g; cart-double-pendulum: M, …": each plant's parameter names, from the plant.
QString parameterNames()
{
    QStringList plants;
    for (const std::string& id : core::plantIds()) {
        QStringList names;
        for (const core::PlantParameter& p : core::makePlant(id)->parameters()) names << QString::fromStdString(p.name);
        plants << QString::fromStdString(id) + ": " + names.join(", ");
    }
    return plants.join("; ");
}

// Options shared by every command that builds a scenario.
struct ScenarioOptions {
    QCommandLineOption preset{
        "preset", "Start from a preset file (or a built-in :/presets/NAME.json); other options override it.", "FILE"};
    QCommandLineOption plant{"plant", plantChoices(), "P", "pendubot"};
    QCommandLineOption gains{
        "gains",
        "Gains, e.g. c1=5.8,lambda1=1.8,k=3.7,eta=1.4,dbar1=0.2 (also k1, s_scale, p1..p7, y1..y7; the "
        "baselines' lqr_q1..lqr_q2n, lqr_r, smc_a2.., smc_k, smc_phi, st_k1, st_k2).",
        "LIST"};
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
// for), else the paper's case for --plant. A migration's note goes into notes.
std::optional<core::Scenario> baseScenario(const QCommandLineParser& p, const ScenarioOptions& so,
                                           const PresetLoader& load, QString& error, QStringList& notes,
                                           core::EventLog* events = nullptr)
{
    if (p.isSet(so.preset)) {
        if (p.isSet(so.plant)) {
            error = "--plant and --preset together: the preset names its plant";
            return std::nullopt;
        }
        const QString path = p.value(so.preset);
        auto loaded = load(path);
        if (!loaded.ok()) {
            // A file's own trouble names the file already; a field's does not.
            error =
                loaded.error.contains(path) ? "--preset: " + loaded.error : "--preset " + path + ": " + loaded.error;
            return std::nullopt;
        }
        if (!loaded.note.isEmpty()) notes << path + ": " + loaded.note;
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

// A refusal keeps the notes gathered so far (they are printed before the error).
template <typename Request>
Parsed<Request> refuse(QStringList& notes, const QString& error)
{
    Parsed<Request> r;
    r.notes = std::move(notes);
    r.error = error;
    return r;
}

}  // namespace

Parsed<RunRequest> parseRun(const QStringList& args, const PresetLoader& load)
{
    Parsed<RunRequest> out;
    auto refused = [&out](const QString& why) { return refuse<RunRequest>(out.notes, why); };
    QCommandLineParser p;
    p.setApplicationDescription(
        "Simulate one controller on one plant and write its trace as CSV.\n"
        "Defaults are the paper's case for the plant (see the lab's help, page Conventions): its gains,\n"
        "x0, duration, Ts = 1 ms, 4 RK4 substeps, disturbance 0.1·(2r − 1) with seed 1.\n"
        "CSV columns: t,x1..x2n,u,s1..sn,Sn,S1..S(n-1),eta,u_eq,u_reach,u_switch,u_mismatch,d1..dn;\n"
        "with a true plant that is not the model (--plant-error … --quantise), also u_applied (the\n"
        "input the plant received), y1..y2n (the state the controller saw), d_eff (what the model\n"
        "misses, sum of alpha_i (x'_2i - f_i - b_i u)) and D (the bound the law assumes for it).\n"
        "The true plant: the controller uses the nominal model; the simulated plant has the given\n"
        "parameter errors, friction Q = -(b v + F tanh(v / v_s)) per joint and at the cart, |u| <= u_max,\n"
        "an actuation delay, then a first-order lag; the controller sees the state delayed, then with\n"
        "Gaussian noise or quantised by encoders (rates by differencing). All off by default.\n"
        "Budgets: at most --max-samples rows (default 10000000) and --max-bytes of CSV (default 2G);\n"
        "a run over either is refused (exit 2 before it starts, exit 1 if the bytes run out midway).");
    p.addHelpOption();
    ScenarioOptions so;
    QCommandLineOption controller{"controller",
                                  "The lane to run: " + qs(core::controllerIdList()) +
                                      " (required; a controller the scenario has no lane of takes over its first "
                                      "lane, with that lane's parameters).",
                                  "C"};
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
    QCommandLineOption plantError{
        "plant-error", "True plant's parameter errors in percent, e.g. m1=+20%,l1=-5% (" + parameterNames() + ").",
        "NAME=P%,…"};
    QCommandLineOption friction{"friction",
                                "Friction, e.g. joint1_viscous=0.001,cart_coulomb=0.5,v_s=0.01 (joints: joint1, "
                                "joint2, cart; N·m·s/rad or N·s/m, N·m or N; v_s default 0.01).",
                                "LIST"};
    QCommandLineOption uMax{"u-max", "Actuator limit: |applied u| <= U (N·m or N), U > 0.", "U"};
    QCommandLineOption lag{"lag", "First-order actuator lag, time constant TAU > 0 s.", "TAU"};
    QCommandLineOption delay{"delay", "Actuation delay: the plant receives u of N samples before.", "N"};
    QCommandLineOption sensorDelay{"sensor-delay", "Measurement delay: the controller sees x of N samples before.",
                                   "N"};
    QCommandLineOption noise{"noise",
                             "Gaussian measurement noise: one sigma for every state entry, or 2n values (rad, "
                             "rad/s, m, m/s); seeded from --seed.",
                             "SIGMA[,…]"};
    QCommandLineOption quantise{"quantise",
                                "Encoders instead of exact positions: counts per revolution, optionally counts per "
                                "metre for the cart (default 100000); rates by differencing.",
                                "COUNTS[,PER_M]"};
    QCommandLineOption kick{"kick",
                            "Push the plant at TIME s: a torque of SIZE N·m on JOINT (joint1, joint2) or a force of "
                            "SIZE N on the cart (cart) for DURATION s (default 0.05); repeatable, added to the "
                            "preset's events.",
                            "TIME:JOINT:SIZE[:DURATION]"};
    p.addOptions({so.preset, so.plant, controller,  so.gains, k1,         sScale,    mismatch,
                  ts,        substeps, integrator,  duration, seed,       amplitude, noDisturbance,
                  x0,        csv,      maxSamples,  maxBytes, plantError, friction,  uMax,
                  lag,       delay,    sensorDelay, noise,    quantise,   kick});
    if (!p.parse(QStringList{"hsmc-cli run"} + args)) return refused(p.errorText());
    if (p.isSet("help")) {
        out.help = p.helpText();
        return out;
    }
    if (!p.positionalArguments().isEmpty())
        return refused("unexpected argument '" + p.positionalArguments().first() + "'");
    if (!p.isSet(controller)) return refused("--controller is required (" + qs(core::controllerIdList()) + ")");
    const QString ctl = p.value(controller);
    if (!core::findControllerKind(ctl.toStdString()))
        return refused("--controller: '" + ctl + "' is not a controller (known: " + qs(core::controllerIdList()) + ")");
    if (!p.isSet(csv)) return refused("--csv is required (a file name, or - for standard output)");
    if (p.value(csv).isEmpty())
        return refused("--csv: the file name is empty (give a file name, or - for standard output)");

    io::RunBudget budget = io::RunBudget::cliTrace();
    if (p.isSet(maxSamples)) {
        const auto v = OptionValues::whole(p.value(maxSamples), 1, std::numeric_limits<long long>::max());
        if (!v) return refused("--max-samples: '" + p.value(maxSamples) + "' is not a whole number ≥ 1");
        budget.maxSamples = static_cast<std::uint64_t>(*v);
    }
    if (p.isSet(maxBytes)) {
        const auto v = OptionValues::bytes(p.value(maxBytes));
        if (!v)
            return refused("--max-bytes: '" + p.value(maxBytes) +
                           "' is not a byte count ≥ 1 (digits, optionally followed by K, M, G or T)");
        budget.maxBytes = *v;
    }

    QString error;
    core::EventLog events;
    auto scenario = baseScenario(p, so, load, error, out.notes, &events);
    if (!scenario) return refused(error);
    core::Scenario& s = *scenario;
    if (p.isSet(so.gains) && !applyGains(s, p.value(so.gains), error)) return refused(error);

    auto setAll = [&](const QCommandLineOption& o, const char* name, double v) {
        for (core::Lane& lane : s.lanes)
            if (auto why = core::setParameter(lane.params, name, v)) error = optionName(o) + ": " + qs(*why);
    };
    if (auto v = number(p, k1, error)) setAll(k1, "k1", *v);
    if (auto v = number(p, sScale, error)) setAll(sScale, "s_scale", *v);
    if (!error.isEmpty()) return refused(error);
    if (p.isSet(mismatch)) {
        const auto m = core::mismatchFromString(p.value(mismatch).toStdString());
        if (!m) return refused("--mismatch: '" + p.value(mismatch) + "' is not sgn, sat or none");
        for (core::Lane& lane : s.lanes) lane.params.mismatch = *m;
    }
    if (auto v = number(p, ts, error)) s.sim.ts = *v;
    if (auto v = number(p, duration, error)) s.duration = *v;
    if (auto v = number(p, amplitude, error)) s.sim.amplitude = *v;
    if (!error.isEmpty()) return refused(error);
    if (p.isSet(substeps)) {
        // The range is the core's (validate below); here only "a whole number".
        const auto v = OptionValues::whole(p.value(substeps), 1, std::numeric_limits<int>::max());
        if (!v) return refused("--substeps: '" + p.value(substeps) + "' is not a whole number ≥ 1");
        s.sim.substeps = static_cast<int>(*v);
    }
    if (p.isSet(integrator)) {
        const QString name = p.value(integrator);
        if (name == "rk4")
            s.sim.integrator = core::Integrator::Rk4;
        else if (name == "controlled")
            s.sim.integrator = core::Integrator::Controlled;
        else
            return refused("--integrator: '" + name + "' is not rk4 or controlled");
    }
    if (p.isSet(seed)) {
        const auto v = OptionValues::unsignedWhole(p.value(seed));
        if (!v) return refused("--seed: '" + p.value(seed) + "' is not a whole number from 0 to 2^64 − 1");
        s.sim.seed = *v;
    }
    if (p.isSet(noDisturbance)) s.sim.disturbance = false;
    if (p.isSet(x0)) {
        std::string why;
        const auto values = core::parseNumberList(p.value(x0).toStdString(), why);
        if (!values) return refused("--x0: " + qs(why));
        const auto plant = core::makePlant(s.plant);
        if (static_cast<int>(values->size()) != plant->states())
            return refused(QString("--x0: the %1 has %2 states, got %3 values")
                               .arg(qs(plant->displayName()))
                               .arg(plant->states())
                               .arg(values->size()));
        s.x0 = core::State{};
        for (std::size_t j = 0; j < values->size(); ++j) s.x0[j] = (*values)[j];
    }
    if (p.isSet(plantError) && !applyPlantErrors(s, p.value(plantError), error)) return refused(error);
    if (p.isSet(friction) && !applyFriction(s, p.value(friction), error)) return refused(error);
    auto positive = [&](const QCommandLineOption& o, double& target) {
        if (!p.isSet(o)) return true;
        const auto v = OptionValues::number(p.value(o));
        if (!v || !(*v > 0.0)) {
            error = optionName(o) + ": '" + p.value(o) + "' is not a finite number > 0";
            return false;
        }
        target = *v;
        return true;
    };
    if (!positive(uMax, s.truePlant.uMax) || !positive(lag, s.truePlant.lag)) return refused(error);
    auto samples = [&](const QCommandLineOption& o, int& target) {
        if (!p.isSet(o)) return true;
        const auto v = OptionValues::whole(p.value(o), 0, core::kMaxDelaySamples);
        if (!v) {
            error = optionName(o) + ": '" + p.value(o) + "' is not a whole number of samples from 0 to " +
                    QString::number(core::kMaxDelaySamples);
            return false;
        }
        target = static_cast<int>(*v);
        return true;
    };
    if (!samples(delay, s.truePlant.actuationDelay) || !samples(sensorDelay, s.truePlant.measurementDelay))
        return refused(error);
    if (p.isSet(noise) && p.isSet(quantise))
        return refused("--noise and --quantise together: the controller sees either noisy or quantised states");
    const int states = core::makePlant(s.plant)->states();
    if (p.isSet(noise)) {
        std::string why;
        const auto values = core::parseNumberList(p.value(noise).toStdString(), why);
        if (!values) return refused("--noise: " + qs(why));
        if (values->size() != 1 && static_cast<int>(values->size()) != states)
            return refused(
                QString("--noise: give one sigma or %1 (one per state entry), got %2").arg(states).arg(values->size()));
        for (double v : *values)
            if (!(v >= 0.0)) return refused("--noise: every sigma must be ≥ 0");
        s.truePlant.measurement = core::Measurement::Noise;
        for (int j = 0; j < states; ++j) s.truePlant.noiseSigma[j] = (*values)[values->size() == 1 ? 0 : j];
    }
    if (p.isSet(quantise)) {
        std::string why;
        const auto values = core::parseNumberList(p.value(quantise).toStdString(), why);
        if (!values) return refused("--quantise: " + qs(why));
        if (values->size() > 2) return refused("--quantise: give COUNTS or COUNTS,PER_METRE");
        for (double v : *values)
            if (!(v >= 1.0)) return refused("--quantise: counts must be numbers ≥ 1");
        s.truePlant.measurement = core::Measurement::Quantised;
        s.truePlant.countsPerRev = (*values)[0];
        if (values->size() == 2) s.truePlant.countsPerMetre = (*values)[1];
    }
    // A baseline (or any controller) the scenario has no lane of runs on the first lane: its
    // parameters hold every controller's gains (the plant's defaults, or the preset's).
    if (!core::findLane(s, ctl.toStdString())) s.lanes.front().controller = ctl.toStdString();
    if (auto why = core::validate(s)) return refused(qs(*why));
    const auto lane = core::findLane(s, ctl.toStdString());
    if (!lane) return refused("--controller: the scenario has no " + ctl + " lane");
    // The fewest bytes a row can take is "0," per column: a run that passes the byte budget even
    // then is refused before it starts; otherwise the budget is enforced while writing.
    const auto plant = core::makePlant(s.plant, s.plantParams);
    const int columns = static_cast<int>(core::CsvWriter::columns(plant->subsystems(), !s.truePlant.ideal()).size());
    if (auto why = budget.check(s, 2 * columns)) return refused(*why);

    for (const QString& k : p.values(kick))
        if (!addKick(k, s, events, error)) return refused("--kick " + k + ": " + error);

    out.request = RunRequest{std::move(s), std::move(events), *lane, ctl, p.value(csv), budget};
    return out;
}

Parsed<core::Scenario> parseBounds(const QStringList& args, const PresetLoader& load)
{
    Parsed<core::Scenario> out;
    QCommandLineParser p;
    p.setApplicationDescription(
        "Print each slope bound c_i0 (eq. 4: 0 < c_i < c_i0; the lab's Help ▸ Method, slope bounds) and\n"
        "whether the gains respect it.");
    p.addHelpOption();
    ScenarioOptions so;
    QCommandLineOption plantError{
        "plant-error", "Also the bounds of a true plant with these parameter errors, e.g. m1=+20%.", "NAME=P%,…"};
    p.addOptions({so.preset, so.plant, so.gains, plantError});
    if (!p.parse(QStringList{"hsmc-cli bounds"} + args)) return refuse<core::Scenario>(out.notes, p.errorText());
    if (p.isSet("help")) {
        out.help = p.helpText();
        return out;
    }
    if (!p.positionalArguments().isEmpty())
        return refuse<core::Scenario>(out.notes, "unexpected argument '" + p.positionalArguments().first() + "'");
    QString error;
    auto s = baseScenario(p, so, load, error, out.notes);
    if (!s) return refuse<core::Scenario>(out.notes, error);
    if (p.isSet(so.gains) && !applyGains(*s, p.value(so.gains), error)) return refuse<core::Scenario>(out.notes, error);
    if (p.isSet(plantError) && !applyPlantErrors(*s, p.value(plantError), error))
        return refuse<core::Scenario>(out.notes, error);
    out.request = std::move(*s);
    return out;
}

}  // namespace hsmc::app
