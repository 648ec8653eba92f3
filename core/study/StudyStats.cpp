// SPDX-License-Identifier: MIT
#include "study/StudyStats.h"

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace hsmc::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Largest n for which the exact null distribution of W+ is counted (2^25 sign patterns, held as
// counts over W+ = 0 … n(n+1)/2: doubles count them exactly up to 2^53).
constexpr std::size_t kExactWilcoxon = 25;

MetricSummary::PerLane perLane(std::vector<double> values)
{
    MetricSummary::PerLane p;
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    p.n = values.size();
    p.q05 = quantile(values, 0.05);
    p.q25 = quantile(values, 0.25);
    p.median = quantile(values, 0.5);
    p.q75 = quantile(values, 0.75);
    p.q95 = quantile(values, 0.95);
    return p;
}

// Two-sided exact p of W+ = w under H0 (each sign ±1 with probability ½, no ties): the number of
// sign patterns with each W+ by dynamic programming over the ranks 1 … n.
double exactWilcoxonP(std::size_t n, double w)
{
    const std::size_t maxW = n * (n + 1) / 2;
    std::vector<double> count(maxW + 1, 0.0);
    count[0] = 1.0;
    for (std::size_t r = 1; r <= n; ++r)
        for (std::size_t s = maxW; s >= r; --s) count[s] += count[s - r];
    const double total = std::ldexp(1.0, static_cast<int>(n));
    const auto k = static_cast<std::size_t>(std::llround(w));
    double below = 0.0, above = 0.0;  // P(W+ ≤ w), P(W+ ≥ w)
    for (std::size_t s = 0; s <= maxW; ++s) {
        if (s <= k) below += count[s];
        if (s >= k) above += count[s];
    }
    return std::min(1.0, 2.0 * std::min(below, above) / total);
}

}  // namespace

Interval wilsonInterval(std::size_t successes, std::size_t n, double level)
{
    if (n == 0 || successes > n || !(level > 0.0 && level < 1.0)) return {0.0, 1.0};
    const double z = boost::math::quantile(boost::math::normal(), 0.5 + level / 2.0);
    const double nn = static_cast<double>(n);
    const double p = static_cast<double>(successes) / nn;
    const double z2 = z * z;
    const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
    const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
    // At p = 0 or 1 the score interval ends exactly at 0 or 1; rounding would leave a hair.
    return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

McNemarTest mcnemar(std::span<const bool> a, std::span<const bool> b)
{
    McNemarTest t;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (a[i] && !b[i]) ++t.onlyA;
        if (b[i] && !a[i]) ++t.onlyB;
    }
    const std::size_t n = t.onlyA + t.onlyB;
    if (n == 0) return t;
    // Under H0 the discordant pairs split like a fair coin: onlyA ~ Bin(b + c, ½).
    const boost::math::binomial coin(static_cast<double>(n), 0.5);
    const double tail = boost::math::cdf(coin, static_cast<double>(std::min(t.onlyA, t.onlyB)));
    t.pValue = std::min(1.0, 2.0 * tail);
    return t;
}

WilcoxonTest wilcoxonSignedRank(std::span<const double> differences)
{
    std::vector<double> d;
    for (double x : differences)
        if (std::isfinite(x) && x != 0.0) d.push_back(x);
    WilcoxonTest t;
    t.n = d.size();
    if (t.n == 0) return t;
    std::vector<std::size_t> order(t.n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t i, std::size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
    // Average ranks over runs of equal |d|; Σ(t³ − t) of the runs for the variance's tie term.
    double tieTerm = 0.0;
    bool ties = false;
    for (std::size_t first = 0; first < t.n;) {
        std::size_t last = first + 1;
        while (last < t.n && std::abs(d[order[last]]) == std::abs(d[order[first]])) ++last;
        const double rank = (static_cast<double>(first + 1) + static_cast<double>(last)) / 2.0;
        const double size = static_cast<double>(last - first);
        if (last - first > 1) ties = true;
        tieTerm += size * size * size - size;
        for (std::size_t k = first; k < last; ++k)
            if (d[order[k]] > 0.0) t.wPlus += rank;
        first = last;
    }
    const double n = static_cast<double>(t.n);
    if (t.n <= kExactWilcoxon && !ties) {
        t.pValue = exactWilcoxonP(t.n, t.wPlus);
        return t;
    }
    const double mean = n * (n + 1.0) / 4.0;
    const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tieTerm / 48.0;
    if (!(variance > 0.0)) return t;
    const double z = std::max(0.0, std::abs(t.wPlus - mean) - 0.5) / std::sqrt(variance);
    t.pValue = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), z)));
    return t;
}

double quantile(std::span<const double> values, double q)
{
    if (!(q >= 0.0 && q <= 1.0)) return kNaN;
    std::vector<double> x;
    for (double v : values)
        if (std::isfinite(v)) x.push_back(v);
    if (x.empty()) return kNaN;
    std::sort(x.begin(), x.end());
    const double h = (static_cast<double>(x.size()) - 1.0) * q;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= x.size()) return x.back();
    return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

StudySummary summarise(std::span<const CellResult> results)
{
    StudySummary s;
    s.cells = results.size();
    const std::size_t lanes = results.empty() ? 0 : results.front().lanes.size();
    // A refused lane never ran: it is neither a success nor a failure of its controller.
    auto ran = [](const LaneOutcome& o) { return o.status != RunStatus::Refused; };
    s.success.resize(lanes);
    for (std::size_t l = 0; l < lanes; ++l) {
        StudySummary::LaneRate& rate = s.success[l];
        for (const CellResult& c : results)
            if (l < c.lanes.size() && ran(c.lanes[l])) {
                ++rate.n;
                if (c.lanes[l].success) ++rate.successes;
            }
        rate.wilson95 = wilsonInterval(rate.successes, rate.n);
    }
    const bool paired = lanes >= 2;
    if (paired) {
        // std::vector<bool> is not contiguous: plain bool arrays for the spans.
        const auto a = std::make_unique<bool[]>(results.size()), b = std::make_unique<bool[]>(results.size());
        std::size_t pairs = 0;
        for (const CellResult& c : results)
            if (c.lanes.size() >= 2 && ran(c.lanes[0]) && ran(c.lanes[1])) {
                a[pairs] = c.lanes[0].success;
                b[pairs] = c.lanes[1].success;
                ++pairs;
            }
        s.successTest = mcnemar({a.get(), pairs}, {b.get(), pairs});
    }
    for (StudyMetric m : kStudyMetrics) {
        if (m == StudyMetric::Success) continue;
        MetricSummary ms;
        ms.metric = m;
        for (std::size_t l = 0; l < lanes; ++l) {
            std::vector<double> v;
            for (const CellResult& c : results)
                if (l < c.lanes.size()) v.push_back(metricValue(c.lanes[l], m));
            ms.lanes.push_back(perLane(std::move(v)));
        }
        std::vector<double> diff;
        if (paired)
            for (const CellResult& c : results) {
                if (c.lanes.size() < 2) continue;
                const double d = metricValue(c.lanes[1], m) - metricValue(c.lanes[0], m);
                if (std::isfinite(d)) diff.push_back(d);
            }
        ms.difference = perLane(diff);
        ms.test = wilcoxonSignedRank(diff);
        s.metrics.push_back(std::move(ms));
    }
    return s;
}

}  // namespace hsmc::core
