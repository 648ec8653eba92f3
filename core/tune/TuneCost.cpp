// SPDX-License-Identifier: MIT
#include "tune/TuneCost.h"

#include "model/Format.h"
#include "study/StudyStats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hsmc::core {

namespace {

struct MetricName {
    TuneMetric metric;
    std::string_view id;
};
constexpr MetricName kNames[] = {
    {TuneMetric::SettlingTime, "settling_time"},
    {TuneMetric::Iae, "iae"},
    {TuneMetric::IaeX1, "iae_x1"},
    {TuneMetric::PeakAbsU, "peak_u"},
    {TuneMetric::IntegralU2, "u2"},
    {TuneMetric::Chattering, "chattering"},
};

}  // namespace

std::string_view metricId(TuneMetric m)
{
    for (const MetricName& n : kNames)
        if (n.metric == m) return n.id;
    return "?";
}

std::optional<TuneMetric> tuneMetricFromId(std::string_view id)
{
    for (const MetricName& n : kNames)
        if (n.id == id) return n.metric;
    return std::nullopt;
}

std::string tuneMetricIds()
{
    std::string out;
    for (const MetricName& n : kNames) out += (out.empty() ? "" : ", ") + std::string(n.id);
    return out;
}

std::optional<Aggregate> aggregateFromString(std::string_view s)
{
    if (s == "mean") return Aggregate{AggregateKind::Mean, 0.0};
    if (s == "worst") return Aggregate{AggregateKind::Worst, 1.0};
    if (s.size() >= 2 && s[0] == 'q') {
        const auto p = parseNumber(s.substr(1));
        if (p && *p > 0.0 && *p < 100.0) return Aggregate{AggregateKind::Quantile, *p / 100.0};
    }
    return std::nullopt;
}

std::string toString(const Aggregate& a)
{
    switch (a.kind) {
        case AggregateKind::Mean:
            return "mean";
        case AggregateKind::Worst:
            return "worst";
        case AggregateKind::Quantile:
            return "q" + num(100.0 * a.q);
    }
    return "mean";
}

double aggregate(std::span<const double> values, const Aggregate& a)
{
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    switch (a.kind) {
        case AggregateKind::Mean: {
            double sum = 0.0;
            for (const double v : values) sum += v;
            return sum / static_cast<double>(values.size());
        }
        case AggregateKind::Worst:
            return *std::max_element(values.begin(), values.end());
        case AggregateKind::Quantile:
            return quantile(values, a.q);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

bool failed(const RunResult& r)
{
    return !r.finished() || r.lanes.empty();
}

double metricValue(const RunResult& r, TuneMetric m, double duration)
{
    if (r.lanes.empty()) return std::numeric_limits<double>::quiet_NaN();
    const Metrics& x = r.lanes[0];
    switch (m) {
        case TuneMetric::SettlingTime: {
            const double t = x.settlingTimeAll();
            return std::isfinite(t) ? t : duration;
        }
        case TuneMetric::Iae: {
            double sum = 0.0;
            for (int j = 0; j < x.states; j += 2) sum += x.iae[static_cast<std::size_t>(j)];
            return sum;
        }
        case TuneMetric::IaeX1:
            return x.iae[0];
        case TuneMetric::PeakAbsU:
            return x.peakAbsU;
        case TuneMetric::IntegralU2:
            return x.integralU2;
        case TuneMetric::Chattering:
            return x.chatteringIndex;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

namespace {

// One draw as the cost sees it: a failure (with how far it got) or its metric values, per term.
struct DrawMeasure {
    bool failed = false;
    double tEnd = 0.0;
    std::vector<double> values;
};

CandidateCost combine(const std::vector<DrawMeasure>& draws, const CostSpec& spec, double duration)
{
    CandidateCost out;
    const std::size_t terms = spec.terms.size();
    std::vector<double> total;
    std::vector<std::vector<double>> weighted(terms), raw(terms);
    for (const DrawMeasure& d : draws) {
        if (d.failed) {
            ++out.failures;
            const double reached = duration > 0.0 ? std::clamp(d.tEnd / duration, 0.0, 1.0) : 0.0;
            const double penalty = spec.penalty * (2.0 - reached);
            total.push_back(penalty);
            for (std::size_t t = 0; t < terms; ++t) weighted[t].push_back(penalty);
            continue;
        }
        double sum = 0.0;
        for (std::size_t t = 0; t < terms; ++t) {
            const double v = d.values[t];
            // A metric that is not a number (it cannot be, for a finished run) counts as a failure.
            const double w = std::isfinite(v) ? spec.terms[t].weight * v : spec.penalty;
            sum += w;
            weighted[t].push_back(w);
            raw[t].push_back(v);
        }
        total.push_back(sum);
    }
    out.cost = aggregate(total, spec.over);
    for (std::size_t t = 0; t < terms; ++t) {
        out.objectives.push_back(aggregate(weighted[t], spec.over));
        out.metrics.push_back(aggregate(raw[t], spec.over));
    }
    return out;
}

}  // namespace

CandidateCost candidateCost(std::span<const RunResult> runs, const CostSpec& spec, double duration)
{
    std::vector<DrawMeasure> draws;
    for (const RunResult& r : runs) {
        DrawMeasure d{failed(r), r.tEnd, {}};
        if (!d.failed)
            for (const CostTerm& t : spec.terms) d.values.push_back(metricValue(r, t.metric, duration));
        draws.push_back(std::move(d));
    }
    return combine(draws, spec, duration);
}

std::optional<StudyMetric> studyMetric(TuneMetric m)
{
    switch (m) {
        case TuneMetric::SettlingTime:
            return StudyMetric::SettlingTime;
        case TuneMetric::Iae:
            return StudyMetric::Iae;
        case TuneMetric::PeakAbsU:
            return StudyMetric::PeakAbsU;
        case TuneMetric::Chattering:
            return StudyMetric::ChatteringIndex;
        case TuneMetric::IaeX1:
        case TuneMetric::IntegralU2:
            return std::nullopt;
    }
    return std::nullopt;
}

std::optional<CandidateCost> candidateCost(std::span<const LaneOutcome> lanes, const CostSpec& spec, double duration)
{
    std::vector<DrawMeasure> draws;
    for (const LaneOutcome& o : lanes) {
        // Running: the lane reached its duration (StudyRunner.h).
        DrawMeasure d{o.status != RunStatus::Running, o.tEnd, {}};
        for (const CostTerm& t : spec.terms) {
            const auto m = studyMetric(t.metric);
            if (!m) return std::nullopt;
            double v = metricValue(o, *m);
            // The study reports a run that never settled as NaN; the cost counts its duration.
            if (t.metric == TuneMetric::SettlingTime && std::isnan(v)) v = duration;
            if (!d.failed) d.values.push_back(v);
        }
        draws.push_back(std::move(d));
    }
    return combine(draws, spec, duration);
}

CandidateCost combineLanes(std::vector<CandidateCost> lanes)
{
    if (lanes.size() == 1) return std::move(lanes.front());
    CandidateCost out;
    if (lanes.empty()) return out;
    const double share = 1.0 / static_cast<double>(lanes.size());
    out.objectives.assign(lanes.front().objectives.size(), 0.0);
    out.metrics.assign(lanes.front().metrics.size(), 0.0);
    for (const CandidateCost& l : lanes) {
        out.cost += share * l.cost;
        for (std::size_t t = 0; t < out.objectives.size(); ++t) out.objectives[t] += share * l.objectives[t];
        for (std::size_t t = 0; t < out.metrics.size(); ++t) out.metrics[t] += share * l.metrics[t];
        out.failures += l.failures;
    }
    out.lanes = std::move(lanes);
    return out;
}

}  // namespace hsmc::core
