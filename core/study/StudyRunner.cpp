// SPDX-License-Identifier: MIT
// Running a study's cells. Each lane of a cell is run as a batch item of its own (the cell's
// scenario with that lane alone, RunOptions::lanes): the simulator stops every lane when one
// falls, and a study compares lanes pairwise, so one controller's fall must not end the other's
// run. A lane alone meets the same disturbance and noise as it would side by side (they are drawn
// once per sample for every lane), so its trace is the one it has in the side-by-side run.
#include "study/StudyRunner.h"

#include "batch/Batch.h"
#include "control/ControllerKind.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace hsmc::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Cells per runBatch call: progress is reported per finished chunk, so a chunk is small enough
// for a map to fill in steadily (a sixteenth of the cells, at most 1024) and large enough to keep
// every worker busy: each chunk ends with the batch kernel's packs running part-empty, which cost
// a 64-cell chunk about a fifth of a 64 × 64 study's time. Results never depend on it.
std::size_t chunkCells(std::size_t cells)
{
    return std::clamp<std::size_t>(cells / 16, 64, 1024);
}

struct MetricText {
    StudyMetric metric;
    std::string_view id, label, unit;
};
constexpr MetricText kMetricText[] = {
    {StudyMetric::Success, "success", "success", ""},
    {StudyMetric::SettlingTime, "settling_time", "settling time", "s"},
    {StudyMetric::Iae, "iae", "integral of |position| (IAE)", "state units·s"},
    {StudyMetric::PeakAbsU, "peak_u", "peak |u|", "N·m or N"},
    {StudyMetric::RmsULastSecond, "rms_u_last_s", "RMS of u over the last second", "N·m or N"},
    {StudyMetric::ChatteringIndex, "chattering", "chattering index Σ|Δu|/T", "N·m/s or N/s"},
};

const MetricText& text(StudyMetric m)
{
    for (const MetricText& t : kMetricText)
        if (t.metric == m) return t;
    return kMetricText[0];
}

LaneOutcome outcome(const RunResult& r, const Metrics& m, const SuccessCriteria& success)
{
    LaneOutcome o;
    o.status = r.status;
    o.tEnd = r.tEnd;
    o.settlingTime = m.settlingTimeAll();
    o.iae = 0.0;
    for (int j = 0; j < m.states; j += 2) o.iae += m.iae[j];
    o.peakAbsU = m.peakAbsU;
    o.rmsULastSecond = r.finished() ? m.rmsULastSecond : kNaN;
    o.chatteringIndex = m.chatteringIndex;
    o.success = r.finished() && std::isfinite(o.settlingTime) && o.settlingTime <= success.settleWithin;
    return o;
}

// A lane that never ran (a refused cell, or a run refused before its first sample).
LaneOutcome notRun(RunStatus status)
{
    LaneOutcome o;
    o.status = status;
    o.settlingTime = o.iae = o.peakAbsU = o.rmsULastSecond = o.chatteringIndex = kNaN;
    return o;
}

// Lane l's outcome from the run of that lane alone; the message prefixed with the controller's
// name when the simulator's own does not say which lane it was.
void addLane(CellResult& cell, const Scenario& sc, std::size_t l, const RunResult& r, const SuccessCriteria& success)
{
    if (r.lanes.empty())
        cell.lanes.push_back(notRun(r.status));
    else
        cell.lanes.push_back(outcome(r, r.lanes[0], success));
    if (r.message.empty() || r.finished()) return;
    const ControllerKind* kind = findControllerKind(sc.lanes[l].controller);
    const std::string name = kind ? std::string(kind->displayName) : sc.lanes[l].controller;
    const std::string line = r.message.rfind(name, 0) == 0 ? r.message : name + ": " + r.message;
    cell.message += (cell.message.empty() ? "" : "; ") + line;
}

CellResult refusedCell(const StudySpec& s, std::size_t index, std::vector<double> values, const std::string& why)
{
    CellResult c{index, std::move(values), {}, why};
    c.lanes.assign(s.base.lanes.size(), notRun(RunStatus::Refused));
    return c;
}

Scenario laneAlone(const Scenario& sc, std::size_t l)
{
    Scenario one = sc;
    one.lanes = {sc.lanes[l]};
    return one;
}

}  // namespace

std::string_view metricId(StudyMetric m)
{
    return text(m).id;
}

std::string_view metricLabel(StudyMetric m)
{
    return text(m).label;
}

std::string_view metricUnit(StudyMetric m)
{
    return text(m).unit;
}

std::optional<StudyMetric> metricFromId(std::string_view id)
{
    for (const MetricText& t : kMetricText)
        if (t.id == id) return t.metric;
    return std::nullopt;
}

double metricValue(const LaneOutcome& o, StudyMetric m)
{
    switch (m) {
        case StudyMetric::Success:
            return o.success ? 1.0 : 0.0;
        case StudyMetric::SettlingTime:
            return o.settlingTime;
        case StudyMetric::Iae:
            return o.iae;
        case StudyMetric::PeakAbsU:
            return o.peakAbsU;
        case StudyMetric::RmsULastSecond:
            return o.rmsULastSecond;
        case StudyMetric::ChatteringIndex:
            return o.chatteringIndex;
    }
    return kNaN;
}

CellResult runCell(const StudySpec& s, std::size_t index, const std::atomic<bool>* cancel)
{
    CellScenario cs = cellScenario(s, index);
    std::vector<double> values = index < cellCount(s) ? cellValues(s, index) : std::vector<double>{};
    if (cs.refused) return refusedCell(s, index, std::move(values), *cs.refused);
    CellResult cell{index, std::move(values), {}, {}};
    for (std::size_t l = 0; l < cs.scenario.lanes.size(); ++l) {
        RunOptions o;
        o.cancel = cancel;
        const RunResult r = runAndMeasure(laneAlone(cs.scenario, l), o);
        addLane(cell, cs.scenario, l, r, s.success);
    }
    return cell;
}

std::vector<CellResult> runCells(const StudySpec& s, std::span<const std::size_t> cells, const StudyRunOptions& options)
{
    std::vector<CellResult> out;
    out.reserve(cells.size());
    std::size_t done = 0;
    auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
    const std::size_t chunk = chunkCells(cells.size());
    for (std::size_t first = 0; first < cells.size() && !cancelled(); first += chunk) {
        const std::size_t last = std::min(cells.size(), first + chunk);
        // Every lane of every runnable cell of the chunk, as one item each.
        std::vector<CellScenario> scenarios;
        std::vector<Scenario> items;
        std::vector<std::size_t> firstItem;  // per cell of the chunk: its lane 0's item
        scenarios.reserve(last - first);
        for (std::size_t c = first; c < last; ++c) {
            scenarios.push_back(cellScenario(s, cells[c]));
            firstItem.push_back(items.size());
            const CellScenario& cs = scenarios.back();
            if (cs.refused) continue;
            for (std::size_t l = 0; l < cs.scenario.lanes.size(); ++l) items.push_back(laneAlone(cs.scenario, l));
        }
        BatchOptions batch;
        batch.threads = options.threads;
        batch.cancel = options.cancel;
        const std::vector<RunResult> results = runBatch(items, batch);
        for (std::size_t c = first; c < last; ++c) {
            const CellScenario& cs = scenarios[c - first];
            const std::size_t index = cells[c];
            std::vector<double> values = index < cellCount(s) ? cellValues(s, index) : std::vector<double>{};
            CellResult cell;
            if (cs.refused) {
                cell = refusedCell(s, index, std::move(values), *cs.refused);
            } else {
                cell = CellResult{index, std::move(values), {}, {}};
                bool whole = true;
                for (std::size_t l = 0; l < cs.scenario.lanes.size(); ++l) {
                    const RunResult& r = results[firstItem[c - first] + l];
                    if (r.status == RunStatus::Cancelled) whole = false;
                    addLane(cell, cs.scenario, l, r, s.success);
                }
                if (!whole) continue;  // a cell is never half-reported
            }
            ++done;
            if (options.progress) options.progress(done, cells.size(), cell);
            out.push_back(std::move(cell));
        }
    }
    return out;
}

}  // namespace hsmc::core
