// SPDX-License-Identifier: MIT
#include "PresetWriter.h"

#include "JsonWriter.h"
#include "PresetSchema.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hsmc::io {

namespace {

void writeLane(JsonWriter& w, const core::Lane& lane)
{
    const core::ControllerParams& p = lane.params;
    const auto n = static_cast<std::size_t>(std::clamp(p.n, 1, core::kMaxSubsystems));
    w.beginObject();
    w.field("controller", QString::fromStdString(lane.controller));
    w.field("c", std::span<const double>(p.c.data(), n));
    w.field("lambda", std::span<const double>(p.lambda.data(), n - 1));
    w.field("k", p.k);
    w.field("eta", p.eta);
    w.field("dbar", std::span<const double>(p.dbar.data(), n));
    w.field("mismatch", QString::fromUtf8(core::toString(p.mismatch).data()));
    w.field("s_scale", p.sScale);
    w.beginObject("fuzzy");
    w.field("peaks", std::span<const double>(p.fuzzy.peaks));
    w.field("centres", std::span<const double>(p.fuzzy.centres));
    w.field("k1", p.fuzzy.k1);
    w.endObject();
    w.field("singular_threshold", p.singularThreshold);
    // A baseline's gains only on its own lane, so every file of the hierarchical laws keeps the
    // bytes it had before the baselines existed (its trace CSVs too, which carry the preset).
    if (lane.controller == "lqr") {
        w.beginObject("lqr");
        w.field("q", std::span<const double>(p.lqr.q.data(), 2 * n));
        w.field("r", p.lqr.r);
        w.endObject();
    }
    if (lane.controller == "smc") {
        w.beginObject("smc");
        w.field("a", std::span<const double>(p.smc.a.data(), n));
        w.field("k", p.smc.k);
        w.field("phi", p.smc.phi);
        w.endObject();
    }
    if (lane.controller == "super-twisting") {
        w.beginObject("super_twisting");
        w.field("k1", p.twisting.k1);
        w.field("k2", p.twisting.k2);
        w.endObject();
    }
    w.endObject();
}

// The true plant, all its fields (see resources/presets/README.md); only written when it differs
// from the model, so every ideal scenario keeps the bytes it had before the field existed.
void writeTruePlant(JsonWriter& w, const core::TruePlant& t, int n)
{
    const auto subsystems = static_cast<std::size_t>(std::clamp(n, 1, core::kMaxSubsystems));
    w.beginObject("true_plant");
    w.beginObject("parameter_errors");
    for (const auto& [name, e] : t.error) w.field(name, e);
    w.endObject();
    w.beginObject("friction");
    w.field("viscous", std::span<const double>(t.friction.viscous.data(), subsystems));
    w.field("coulomb", std::span<const double>(t.friction.coulomb.data(), subsystems));
    w.field("v_s", t.friction.smoothing);
    w.endObject();
    w.field("u_max", t.uMax);
    w.field("actuation_delay", t.actuationDelay);
    w.field("lag", t.lag);
    w.field("measurement_delay", t.measurementDelay);
    w.field("measurement", t.measurement == core::Measurement::Noise       ? "noise"
                           : t.measurement == core::Measurement::Quantised ? "quantised"
                                                                           : "exact");
    w.field("noise_sigma", std::span<const double>(t.noiseSigma.data(), 2 * subsystems));
    w.field("counts_per_rev", t.countsPerRev);
    w.field("counts_per_metre", t.countsPerMetre);
    w.endObject();
}

}  // namespace

QByteArray PresetWriter::toJson(const PresetDocument& doc)
{
    const core::Scenario& s = doc.scenario;
    JsonWriter w;
    w.beginObject();
    w.field("schema_version", kPresetSchemaVersion);
    if (!doc.info.name.isEmpty()) w.field("name", doc.info.name);
    if (!doc.info.description.isEmpty()) w.field("description", doc.info.description);

    // Every parameter with its value in effect; an unknown plant or bad parameters fall back
    // step by step instead of throwing.
    std::vector<std::pair<std::string, double>> params;
    int states = core::kMaxStates;
    try {
        std::shared_ptr<const core::Plant> plant;
        try {
            plant = core::makePlant(s.plant, s.plantParams);
        } catch (const std::invalid_argument&) {
            plant = core::makePlant(s.plant);
        }
        states = plant->states();
        for (const auto& p : plant->parameters()) {
            const auto o = s.plantParams.find(p.name);
            params.emplace_back(p.name, o == s.plantParams.end() ? p.value : o->second);
        }
    } catch (const std::invalid_argument&) {
        for (const auto& [name, value] : s.plantParams) params.emplace_back(name, value);
    }
    w.beginObject("plant");
    w.field("id", QString::fromStdString(s.plant));
    w.beginObject("parameters");
    for (const auto& [name, value] : params) w.field(name, value);
    w.endObject();
    w.endObject();

    w.field("x0", std::span<const double>(s.x0.data(), static_cast<std::size_t>(states)));
    w.field("duration", s.duration);
    w.beginArray("lanes");
    for (const core::Lane& lane : s.lanes) writeLane(w, lane);
    w.endArray();

    w.beginObject("simulation");
    w.field("ts", s.sim.ts);
    w.field("substeps", s.sim.substeps);
    w.field("integrator", s.sim.integrator == core::Integrator::Rk4 ? "rk4" : "controlled");
    w.field("abs_tol", s.sim.absTol);
    w.field("rel_tol", s.sim.relTol);
    w.field("divergence_limit", s.sim.divergenceLimit);
    w.beginObject("disturbance");
    w.field("on", s.sim.disturbance);
    w.field("amplitude", s.sim.amplitude);
    const std::string seed = std::to_string(s.sim.seed);
    w.rawField("seed", s.sim.seed <= kLargestJsonExactInteger ? seed : "\"" + seed + "\"");
    w.endObject();
    w.endObject();

    if (!s.truePlant.ideal()) writeTruePlant(w, s.truePlant, states / 2);

    // The plot rows only when chosen: a file with the default rows keeps the bytes it had.
    if (!doc.plots.empty()) {
        w.beginArray("plots");
        for (const std::vector<std::string>& row : doc.plots) {
            std::string line = "[";
            for (std::size_t i = 0; i < row.size(); ++i)
                line += (i ? ", " : "") + jsonString(QString::fromStdString(row[i]));
            w.rawElement(line + "]");
        }
        w.endArray();
    }

    w.beginArray("events");
    for (const core::Event& e : doc.events.events()) w.element(QString::fromStdString(core::toText(e)));
    w.endArray();

    w.endObject();
    return w.finish();
}

}  // namespace hsmc::io
