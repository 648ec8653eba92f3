// SPDX-License-Identifier: MIT
// Fuzz target: simulate what the preset loader accepts. The bytes are a preset (as fuzz_preset
// reads them); an accepted one is run through core::runAndMeasure with every lane (both
// controllers of the lab's pair) and its events, so accepted-but-extreme scenarios — huge gains,
// tiny tolerances, edits mid-run — are exercised, not just parsed.
//
// The bound (skipped, not clamped: the scenario runs as it is or not at all): at most 2 s of
// simulated time and at most 20 000 samples, counted with every Ts an event sets (a Ts edit at
// sample k gives (duration − t_k)/Ts more), at most 64 RK4 substeps (also through events),
// so one input costs at most about 20 000 × 64 plant steps per lane; and at most 2 000 samples
// when the error-controlled integrator is used at any point (it may take up to 20 000 tries per
// sample before it gives up).
//
// Invariants, for every accepted scenario: no crash and no exception; every published sample of
// every lane is finite (t, x, u and its parts, the surfaces, eta, d) with t in [0, duration]; the
// run ends by reaching its duration (status Running, no message) or stops for a documented
// reason — Diverged, Fell, Singular, or Refused for an event that cannot be applied — with a
// message; the samples published are those of t = 0, Ts, … up to the stop; the metrics are
// finite, but settling times, which are a time within the run or NaN ("not settled"; always NaN
// for a run that stopped).
#include "FuzzSupport.h"

#include "Preset.h"
#include "batch/RunAndMeasure.h"
#include "io/ParseList.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace {

using namespace hsmc;

constexpr double kMaxDuration = 2.0;              // s of simulated time
constexpr double kMaxSamples = 20000.0;           // rows per lane, every Ts included
constexpr int kMaxSubsteps = 64;                  // RK4 steps per sample
constexpr double kMaxControlledSamples = 2000.0;  // rows per lane with the controlled integrator

bool isFinite(double v)
{
    return std::isfinite(v);
}

template <typename Array>
bool allFinite(const Array& a)
{
    for (double v : a)
        if (!std::isfinite(v)) return false;
    return true;
}

// Whether the run fits the bound (events that change Ts or the substeps counted in); *maxTs is
// the largest Ts it may run with.
bool withinBound(const core::Scenario& s, const core::EventLog& events, double* maxTs)
{
    if (!(s.duration <= kMaxDuration) || s.sim.substeps > kMaxSubsteps) return false;
    double ts = s.sim.ts, samples = 0.0, t = 0.0;
    bool controlled = s.sim.integrator == core::Integrator::Controlled;
    *maxTs = ts;
    std::uint64_t at = 0;  // the sample the current Ts started at
    auto count = [&](std::uint64_t k) {
        // Samples from `at` up to k (or the end) at the current Ts.
        const double end = std::min(s.duration, t + static_cast<double>(k - at) * ts);
        samples += std::max(0.0, (end - t) / ts);
        t = end;
        at = k;
    };
    for (const core::Event& e : events.events()) {
        if (e.kind != core::EventKind::Edit || e.lanes != 0) continue;
        for (const core::Assignment& a : e.changes) {
            if (a.name == "integrator") {
                controlled = controlled || a.value != "rk4";
            } else if (a.name == "substeps") {
                const auto n = core::parseNumber(a.value);
                if (!n || *n > kMaxSubsteps) return false;
            } else if (a.name == "ts") {
                const auto v = core::parseNumber(a.value);
                if (!v || !(*v > 0.0)) continue;  // refused by the simulator when applied
                count(e.sample);
                ts = *v;
                *maxTs = std::max(*maxTs, ts);
            }
        }
    }
    count(std::numeric_limits<std::uint64_t>::max() / 2);
    return samples + 2.0 <= (controlled ? kMaxControlledSamples : kMaxSamples);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::quietQt();
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const io::PresetResult preset = io::presetFromJson(json);
    if (!preset.ok()) return 0;
    const core::Scenario& s = *preset.scenario;
    double maxTs = 0.0;
    if (!withinBound(s, preset.events, &maxTs)) return 0;

    const int states = core::makePlant(s.plant, s.plantParams)->states();
    std::uint64_t published = 0;
    double lastT = -1.0;
    std::atomic<bool> cancel{false};  // the bound's backstop: never expected to be needed
    core::RunOptions options;
    options.events = &preset.events;
    options.cancel = &cancel;
    options.sink = [&](std::uint64_t k, std::span<const core::Sample> rows) {
        HSMC_FUZZ_CHECK(k == published);
        HSMC_FUZZ_CHECK(rows.size() == s.lanes.size());
        for (const core::Sample& r : rows) {
            HSMC_FUZZ_CHECK(r.t == rows[0].t);
            HSMC_FUZZ_CHECK(isFinite(r.t) && r.t >= 0.0 && r.t > lastT);
            for (int j = 0; j < states; ++j) HSMC_FUZZ_CHECK(isFinite(r.x[j]));
            const core::ControlOutput& c = r.control;
            HSMC_FUZZ_CHECK(isFinite(c.u) && isFinite(c.uEquivalent) && isFinite(c.uReaching) &&
                            isFinite(c.uSwitching) && isFinite(c.uMismatch) && isFinite(c.eta) &&
                            isFinite(c.lumpedBound) && isFinite(c.denominator));
            HSMC_FUZZ_CHECK(allFinite(c.surfaces.s) && allFinite(c.surfaces.layers) && allFinite(c.surfaces.alpha) &&
                            isFinite(c.surfaces.Sn));
            HSMC_FUZZ_CHECK(allFinite(r.d));
        }
        lastT = rows[0].t;
        if (static_cast<double>(++published) > kMaxSamples) cancel = true;
    };
    const core::RunResult result = core::runAndMeasure(s, options);
    if (cancel) return 0;  // past the bound after all (withinBound is an estimate): skipped

    HSMC_FUZZ_CHECK(result.samples == published);
    HSMC_FUZZ_CHECK(result.lanes.size() == s.lanes.size());
    // The last row is the one at t = duration (to within half a sample period).
    HSMC_FUZZ_CHECK(lastT <= s.duration + 0.5 * maxTs + 1e-9 * s.duration);
    switch (result.status) {
        case core::RunStatus::Running:
            HSMC_FUZZ_CHECK(result.message.empty() && published >= 1);
            break;
        case core::RunStatus::Diverged:
        case core::RunStatus::Fell:
        case core::RunStatus::Singular:
        case core::RunStatus::Refused:  // an event that could not be applied; the preset itself was valid
            HSMC_FUZZ_CHECK(!result.message.empty());
            break;
        case core::RunStatus::Cancelled:
            fuzz::fail("a run nobody cancelled says it was cancelled");
    }
    for (const core::Metrics& m : result.lanes) {
        HSMC_FUZZ_CHECK(m.states == states);
        HSMC_FUZZ_CHECK(isFinite(m.duration) && m.duration >= 0.0);
        for (int j = 0; j < states; ++j) {
            const double st = m.settlingTime[j];
            HSMC_FUZZ_CHECK(std::isnan(st) || (st >= 0.0 && st <= m.duration));
            if (!result.finished()) HSMC_FUZZ_CHECK(std::isnan(st));
            HSMC_FUZZ_CHECK(isFinite(m.overshoot[j]) && m.overshoot[j] >= 0.0 && isFinite(m.iae[j]) && m.iae[j] >= 0.0);
        }
        HSMC_FUZZ_CHECK(isFinite(m.peakAbsU) && isFinite(m.integralU2) && isFinite(m.chatteringIndex) &&
                        isFinite(m.rmsULastSecond));
    }
    return 0;
}
