// SPDX-License-Identifier: MIT
#include "PresetSchema.h"

#include "QtText.h"

#include "CoreVerdict.h"
#include "JsonFieldReader.h"
#include "LaneReader.h"
#include "control/ControllerKind.h"
#include "model/Format.h"
#include "sim/Signals.h"

#include <QJsonArray>
#include <QStringList>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hsmc::io {

namespace {

using R = JsonFieldReader;

// Fields of later schema-2 additions (see the version plan): named, so a file that has one is
// refused with "needs a newer HSMC Lab" rather than "unknown field".
constexpr const char* kLaterFields[] = {"signals"};

int readVersion(const QJsonObject& root)
{
    // The version comes first: a newer file may have fields this reader does not know, and
    // "newer than this HSMC Lab" is the useful message then, not "unknown field".
    const QJsonValue v = root.value(QStringLiteral("schema_version"));
    if (v.isUndefined())
        R::refuse(QStringLiteral("schema_version: missing (this HSMC Lab writes %1)").arg(kPresetSchemaVersion));
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()) || v.toDouble() < 1)
        R::refuse(QStringLiteral("schema_version: must be a whole number ≥ 1, got ") + R::describe(v));
    if (v.toDouble() > kPresetSchemaVersion)
        R::refuse(QStringLiteral("schema_version %1 is newer than this HSMC Lab understands (%2)")
                      .arg(R::describe(v))
                      .arg(kPresetSchemaVersion));
    return static_cast<int>(v.toDouble());
}

// The plant and its parameters; returns the plant built with them.
std::shared_ptr<const core::Plant> readPlant(const R& root, core::Scenario& s)
{
    const R o = root.child(QStringLiteral("plant"));
    o.onlyKnownKeys({"id", "parameters"});
    const QString id = o.string(QStringLiteral("id"));
    std::shared_ptr<const core::Plant> defaults;
    try {
        defaults = core::makePlant(id.toStdString());
    } catch (const std::invalid_argument&) {
        QStringList known;
        for (const auto& k : core::plantIds()) known << qs(k);
        R::refuse(
            QStringLiteral("plant.id: unknown plant \"%1\" (known: %2)").arg(id, known.join(QStringLiteral(", "))));
    }
    s.plant = id.toStdString();

    // Every parameter is written out so a file says what it runs; only the values that differ
    // from the paper's are kept as overrides, so a paper preset loads as Scenario::paper().
    const R params = o.child(QStringLiteral("parameters"));
    const auto list = defaults->parameters();
    for (auto it = params.object().begin(); it != params.object().end(); ++it) {
        bool found = false;
        for (const auto& p : list) found = found || it.key() == qs(p.name);
        if (!found) R::refuse(QStringLiteral("unknown field '%1'").arg(params.where(it.key())));
    }
    for (const auto& p : list) {
        const QString key = qs(p.name);
        const double v = params.number(key);
        // The plant's own check, on this value alone: the message is about this field.
        try {
            (void)core::makePlant(s.plant, {{p.name, v}});
        } catch (const std::invalid_argument& e) {
            R::refuse(QStringLiteral("%1: %2, got %3").arg(params.where(key), qs(e.what()), R::describe(v)));
        }
        if (v != p.value) s.plantParams[p.name] = v;
    }
    try {
        return core::makePlant(s.plant, s.plantParams);
    } catch (const std::invalid_argument& e) {
        R::refuse(params.path() + QStringLiteral(": ") + qs(e.what()));
    }
}

// A seed: a whole number 0..2^53, or a decimal string for any 64-bit value (see PresetSchema.h).
std::uint64_t readSeed(const R& d)
{
    const QString where = d.where(QStringLiteral("seed"));
    const QJsonValue v = d.need(QStringLiteral("seed"));
    const QString rule = QStringLiteral(
        "%1: must be a whole number from 0 to 2^53 or a decimal string up to "
        "18446744073709551615, got %2");
    if (v.isDouble()) {
        // Qt keeps integer tokens as qint64: read those exactly, so 2^53 + 1 is refused
        // instead of being rounded to a different seed.
        const qint64 asInt = v.toInteger(-1);
        const double x = v.toDouble();
        if (asInt >= 0 && static_cast<std::uint64_t>(asInt) <= kLargestJsonExactInteger &&
            static_cast<double>(asInt) == x)
            return static_cast<std::uint64_t>(asInt);
        const bool tooBig = asInt > static_cast<qint64>(kLargestJsonExactInteger) ||
                            (x > static_cast<double>(kLargestJsonExactInteger) && x == std::floor(x));
        if (tooBig)
            R::refuse(where + QStringLiteral(": numbers above 2^53 are not exact in JSON; write the seed as a "
                                             "decimal string, e.g. \"%1\"")
                                  .arg(asInt > 0 ? QString::number(asInt) : R::describe(v)));
        R::refuse(rule.arg(where, R::describe(v)));
    }
    if (v.isString()) {
        const QByteArray text = v.toString().toLatin1();
        std::uint64_t seed = 0;
        const char* end = text.constData() + text.size();
        auto [ptr, ec] = std::from_chars(text.constData(), end, seed);
        // from_chars accepts no sign, spaces or prefix for unsigned: digits only, as documented.
        if (text.isEmpty() || ec != std::errc{} || ptr != end) R::refuse(rule.arg(where, R::describe(v)));
        return seed;
    }
    R::refuse(rule.arg(where, R::describe(v)));
}

core::SimulationConfig readSimulation(const R& root)
{
    const R o = root.child(QStringLiteral("simulation"));
    o.onlyKnownKeys({"ts", "substeps", "integrator", "abs_tol", "rel_tol", "divergence_limit", "disturbance"});
    const core::SimulationConfig valid;
    core::SimulationConfig c;
    auto scalar = [&](const R& from, const QString& key, auto&& slot) {
        const double v = from.number(key);
        CoreVerdict::check(valid, from.where(key), v, [&](core::SimulationConfig& q) { slot(q) = v; });
        slot(c) = v;
    };
    scalar(o, QStringLiteral("ts"), [](core::SimulationConfig& q) -> double& { return q.ts; });
    const int substeps = o.wholeNumber(QStringLiteral("substeps"));
    CoreVerdict::check(valid, o.where(QStringLiteral("substeps")), substeps,
                       [&](core::SimulationConfig& q) { q.substeps = substeps; });
    c.substeps = substeps;
    const QString integrator = o.string(QStringLiteral("integrator"));
    if (integrator == QLatin1String("rk4"))
        c.integrator = core::Integrator::Rk4;
    else if (integrator == QLatin1String("controlled"))
        c.integrator = core::Integrator::Controlled;
    else
        R::refuse(QStringLiteral("simulation.integrator: must be \"rk4\" or \"controlled\", got ") +
                  R::describe(integrator));
    scalar(o, QStringLiteral("abs_tol"), [](core::SimulationConfig& q) -> double& { return q.absTol; });
    scalar(o, QStringLiteral("rel_tol"), [](core::SimulationConfig& q) -> double& { return q.relTol; });
    if (o.has(QStringLiteral("divergence_limit")))
        scalar(o, QStringLiteral("divergence_limit"),
               [](core::SimulationConfig& q) -> double& { return q.divergenceLimit; });

    const R d = o.child(QStringLiteral("disturbance"));
    d.onlyKnownKeys({"on", "amplitude", "seed"});
    c.disturbance = d.boolean(QStringLiteral("on"));
    scalar(d, QStringLiteral("amplitude"), [](core::SimulationConfig& q) -> double& { return q.amplitude; });
    c.seed = readSeed(d);
    CoreVerdict::checkWhole(c, o.path());
    return c;
}

std::vector<core::Lane> readLanes(const R& root, const core::Plant& plant)
{
    const QJsonArray a = root.array(QStringLiteral("lanes"));
    std::vector<core::Lane> lanes;
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString at = QStringLiteral("lanes[%1]").arg(i);
        if (!a.at(i).isObject()) R::refuse(at + QStringLiteral(": must be an object, got ") + R::describe(a.at(i)));
        lanes.push_back(LaneReader::lane(R(a.at(i).toObject(), at), plant));
    }
    // How many lanes a scenario may have is the core's to say; it checks the count before the
    // lanes' parameters, so a probe of default lanes gets the count's message.
    if (lanes.empty() || lanes.size() > core::kMaxLanes) {
        core::Scenario probe;
        probe.lanes.resize(lanes.size());
        CoreVerdict::checkWhole(probe, QStringLiteral("lanes"));
    }
    return lanes;
}

// The migration from schema 1: one object per controller, HRSMC then HRFSMC.
std::vector<core::Lane> readLanesV1(const R& root, const core::Plant& plant)
{
    std::vector<core::Lane> lanes;
    for (const char* id : {"hrsmc", "hrfsmc"})
        lanes.push_back({id, LaneReader::parameters(root.child(QLatin1String(id)), plant)});
    return lanes;
}

// The optional "true_plant" of schema 2: every field optional inside it, off when absent; the
// core's validation (core::validate(TruePlant)) judges the values.
core::TruePlant readTruePlant(const R& root, const std::shared_ptr<const core::Plant>& plant)
{
    const R o = root.child(QStringLiteral("true_plant"));
    o.onlyKnownKeys({"parameter_errors", "friction", "u_max", "actuation_delay", "lag", "measurement_delay",
                     "measurement", "noise_sigma", "counts_per_rev", "counts_per_metre"});
    core::TruePlant t;
    const int n = plant->subsystems();
    const QString who = qs(plant->displayName());
    if (o.has(QStringLiteral("parameter_errors"))) {
        const R e = o.child(QStringLiteral("parameter_errors"));
        for (auto it = e.object().begin(); it != e.object().end(); ++it)
            t.error[it.key().toStdString()] = R::numberAt(it.value(), e.where(it.key()));
    }
    if (o.has(QStringLiteral("friction"))) {
        const R f = o.child(QStringLiteral("friction"));
        f.onlyKnownKeys({"viscous", "coulomb", "v_s"});
        const QString count = QStringLiteral("the %1 has %2 joints").arg(who).arg(n);
        if (f.has(QStringLiteral("viscous"))) {
            const auto v = f.numbers(QStringLiteral("viscous"), n, count);
            for (int i = 0; i < n; ++i) t.friction.viscous[i] = v[i];
        }
        if (f.has(QStringLiteral("coulomb"))) {
            const auto v = f.numbers(QStringLiteral("coulomb"), n, count);
            for (int i = 0; i < n; ++i) t.friction.coulomb[i] = v[i];
        }
        if (f.has(QStringLiteral("v_s"))) t.friction.smoothing = f.number(QStringLiteral("v_s"));
    }
    if (o.has(QStringLiteral("u_max"))) t.uMax = o.number(QStringLiteral("u_max"));
    if (o.has(QStringLiteral("lag"))) t.lag = o.number(QStringLiteral("lag"));
    if (o.has(QStringLiteral("actuation_delay"))) t.actuationDelay = o.wholeNumber(QStringLiteral("actuation_delay"));
    if (o.has(QStringLiteral("measurement_delay")))
        t.measurementDelay = o.wholeNumber(QStringLiteral("measurement_delay"));
    if (o.has(QStringLiteral("measurement"))) {
        const QString m = o.string(QStringLiteral("measurement"));
        if (m == QLatin1String("exact"))
            t.measurement = core::Measurement::Exact;
        else if (m == QLatin1String("noise"))
            t.measurement = core::Measurement::Noise;
        else if (m == QLatin1String("quantised"))
            t.measurement = core::Measurement::Quantised;
        else
            R::refuse(o.where(QStringLiteral("measurement")) +
                      QStringLiteral(": must be \"exact\", \"noise\" or \"quantised\", got ") + R::describe(m));
    }
    if (o.has(QStringLiteral("noise_sigma"))) {
        const auto v = o.numbers(QStringLiteral("noise_sigma"), plant->states(),
                                 QStringLiteral("the %1 has %2 states").arg(who).arg(plant->states()));
        for (int j = 0; j < plant->states(); ++j) t.noiseSigma[j] = v[j];
    }
    if (o.has(QStringLiteral("counts_per_rev"))) t.countsPerRev = o.number(QStringLiteral("counts_per_rev"));
    if (o.has(QStringLiteral("counts_per_metre"))) t.countsPerMetre = o.number(QStringLiteral("counts_per_metre"));
    try {
        (void)core::makeTruePlant(plant, t);  // validates t, and that the true plant is a plant
    } catch (const std::invalid_argument& e) {
        R::refuse(o.path() + QStringLiteral(": ") + qs(e.what()));
    }
    return t;
}

core::EventLog readEvents(const R& root, std::size_t laneCount)
{
    core::EventLog log;
    const QJsonArray a = root.array(QStringLiteral("events"));
    std::uint64_t last = 0;
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString at = QStringLiteral("events[%1]").arg(i);
        if (!a.at(i).isString())
            R::refuse(at + QStringLiteral(": must be a string such as \"@1500 edit lanes=3 c1=6\", got ") +
                      R::describe(a.at(i)));
        std::string why;
        const auto e = core::parseEvent(a.at(i).toString().toStdString(), &why);
        if (!e) R::refuse(QStringLiteral("%1: %2").arg(at, qs(why)));
        if (e->kind == core::EventKind::Edit && (e->lanes >> laneCount) != 0)
            R::refuse(QStringLiteral("%1: lanes=%2 names a lane the preset does not have (it has %3)")
                          .arg(at)
                          .arg(e->lanes)
                          .arg(laneCount));
        // The file is what runs: events of one sample apply in file order, so a file out of
        // sample order would not mean what it says.
        if (e->sample < last)
            R::refuse(QStringLiteral("%1: @%2 comes after @%3; list the events in sample order")
                          .arg(at)
                          .arg(e->sample)
                          .arg(last));
        last = e->sample;
        log.add(*e);
    }
    return log;
}

// The optional "plots" of schema 2: the signals of each plot row, by id of the plant's catalogue
// (with the true plant's signals when it is not the model).
std::vector<std::vector<std::string>> readPlots(const R& root, const core::Plant& plant, bool truePlant)
{
    const QJsonArray rows = root.array(QStringLiteral("plots"));
    const std::vector<core::SignalInfo> catalog = core::plotSignals(plant, truePlant);  // what the plots record
    QStringList known;
    for (const core::SignalInfo& s : catalog) known << qs(s.id);
    if (rows.isEmpty())
        R::refuse(
            QStringLiteral("plots: must list at least one row, such as [[\"x1\"], [\"u\", \"u_eq\"]]; leave "
                           "it out for the default rows"));
    if (static_cast<std::size_t>(rows.size()) > kMaxPlotRows)
        R::refuse(QStringLiteral("plots: %1 rows, at most %2").arg(rows.size()).arg(kMaxPlotRows));
    std::vector<std::vector<std::string>> out;
    for (qsizetype i = 0; i < rows.size(); ++i) {
        const QString at = QStringLiteral("plots[%1]").arg(i);
        if (!rows.at(i).isArray() || rows.at(i).toArray().isEmpty())
            R::refuse(at +
                      QStringLiteral(": must be a non-empty array of signal names such as [\"u\", \"u_eq\"], got ") +
                      R::describe(rows.at(i)));
        const QJsonArray row = rows.at(i).toArray();
        std::vector<std::string> ids;
        for (qsizetype j = 0; j < row.size(); ++j) {
            const QString where = QStringLiteral("%1[%2]").arg(at).arg(j);
            if (!row.at(j).isString())
                R::refuse(where + QStringLiteral(": must be a signal name, got ") + R::describe(row.at(j)));
            const std::string id = row.at(j).toString().toStdString();
            if (core::findSignal(catalog, id) < 0)
                R::refuse(
                    QStringLiteral("%1: unknown signal \"%2\"; the %3 has %4")
                        .arg(where, row.at(j).toString(), qs(plant.displayName()), known.join(QStringLiteral(", "))));
            if (std::find(ids.begin(), ids.end(), id) != ids.end())
                R::refuse(QStringLiteral("%1: \"%2\" is already in this row").arg(where, row.at(j).toString()));
            ids.push_back(id);
        }
        out.push_back(std::move(ids));
    }
    return out;
}

PresetResult readDocument(const QJsonObject& json)
{
    PresetResult result;
    const R root(json, QString());
    result.schemaVersion = readVersion(json);
    const bool v1 = result.schemaVersion == 1;
    if (!v1)
        for (const char* later : kLaterFields)
            if (root.has(QLatin1String(later)))
                R::refuse(QStringLiteral("%1: this preset uses a feature of a newer HSMC Lab; open it there")
                              .arg(QLatin1String(later)));
    if (v1)
        root.onlyKnownKeys(
            {"schema_version", "name", "description", "plant", "x0", "duration", "hrsmc", "hrfsmc", "simulation"});
    else
        root.onlyKnownKeys({"schema_version", "name", "description", "plant", "x0", "duration", "lanes", "simulation",
                            "true_plant", "events", "plots"});
    if (root.has(QStringLiteral("name"))) result.info.name = root.string(QStringLiteral("name"));
    if (root.has(QStringLiteral("description"))) result.info.description = root.string(QStringLiteral("description"));

    core::Scenario s;
    const auto plant = readPlant(root, s);
    const QString who = qs(plant->displayName());
    const auto x0 = root.numbers(QStringLiteral("x0"), plant->states(),
                                 QStringLiteral("the %1 needs %2 values").arg(who).arg(plant->states()));
    for (int j = 0; j < plant->states(); ++j) s.x0[j] = x0[j];
    s.sim = readSimulation(root);
    // The duration is judged with this file's plant and Ts (the core relates the two).
    const double duration = root.number(QStringLiteral("duration"));
    core::Scenario probe = core::Scenario::paper(s.plant);
    probe.plantParams = s.plantParams;
    probe.sim = s.sim;
    CoreVerdict::check(probe, QStringLiteral("duration"), duration, [&](core::Scenario& q) { q.duration = duration; });
    s.duration = duration;
    s.lanes = v1 ? readLanesV1(root, *plant) : readLanes(root, *plant);
    if (!v1 && root.has(QStringLiteral("true_plant"))) s.truePlant = readTruePlant(root, plant);
    if (!v1) result.events = readEvents(root, s.lanes.size());
    if (!v1 && root.has(QStringLiteral("plots"))) result.plots = readPlots(root, *plant, !s.truePlant.ideal());
    CoreVerdict::checkWhole(s, QString());
    if (v1)
        result.note =
            QStringLiteral(
                "This preset was written by an older HSMC Lab (preset schema 1). It runs the same; saving it writes "
                "schema %1, which older versions cannot open.")
                .arg(kPresetSchemaVersion);
    result.scenario = std::move(s);
    return result;
}

}  // namespace

PresetResult PresetSchema::read(const QJsonObject& root)
{
    try {
        return readDocument(root);
    } catch (const JsonRefusal& r) {
        PresetResult result;
        result.error = r.why;
        return result;
    }
}

}  // namespace hsmc::io
