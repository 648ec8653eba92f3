// SPDX-License-Identifier: MIT
#include "TraceBuffer.h"

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
// The first whole-run bucket is 4 ms wide: 10 s of run fit in 2500 buckets before the first merge.
constexpr double kInitialBucketWidth = 0.004;
}  // namespace

TraceBuffer::TraceBuffer(double windowSeconds, double ts, std::size_t maxBuckets)
    : maxBuckets_(std::max<std::size_t>(maxBuckets, 16)),
      bucketWidth_(kInitialBucketWidth),
      initialBucketWidth_(kInitialBucketWidth)
{
    configure(windowSeconds, ts);
    buckets_.reserve(maxBuckets_);
}

void TraceBuffer::configure(double windowSeconds, double ts)
{
    const double w = std::clamp(windowSeconds, 0.1, 600.0);
    const double dt = std::clamp(ts, 1e-5, 1.0);
    // A few samples of slack so the window's left edge is always covered; hard cap at 2M rows.
    const auto want = static_cast<std::size_t>(std::min(std::ceil(w / dt) + 8.0, 2.0e6));
    if (want == ring_.size()) return;
    std::vector<Row> next(want);
    const std::size_t keep = std::min(count_, want);
    for (std::size_t i = 0; i < keep; ++i) next[i] = rowAt(count_ - keep + i);
    ring_ = std::move(next);
    head_ = 0;
    count_ = keep;
}

void TraceBuffer::clear()
{
    head_ = 0;
    count_ = 0;
    buckets_.clear();
    bucketWidth_ = initialBucketWidth_;
    lastT_ = 0.0;
    total_ = 0;
}

double TraceBuffer::value(const core::Sample& s, Channel c)
{
    switch (c) {
        case Channel::X1:
            return s.x[0];
        case Channel::X3:
            return s.x[2];
        case Channel::X5:
            return s.x[4];
        case Channel::U:
            return s.control.u;
        case Channel::S1:
            return s.control.surfaces.s[0];
        case Channel::S2:
            return s.control.surfaces.s[1];
        case Channel::S3:
            return s.control.surfaces.s[2];
        case Channel::Sn:
            return s.control.surfaces.Sn;
        case Channel::Count:
            break;
    }
    return 0.0;
}

void TraceBuffer::add(const core::Sample& s)
{
    Row r{s.t, {}};
    for (int c = 0; c < kChannels; ++c) r.v[c] = static_cast<float>(value(s, static_cast<Channel>(c)));

    // Recent window: overwrite the oldest row when full.
    if (count_ < ring_.size()) {
        std::size_t k = head_ + count_;
        if (k >= ring_.size()) k -= ring_.size();
        ring_[k] = r;
        ++count_;
    } else {
        ring_[head_] = r;
        if (++head_ == ring_.size()) head_ = 0;
    }

    // Whole run: extend the last bucket or open a new one (merging pairs first when full).
    double start = std::floor(s.t / bucketWidth_) * bucketWidth_;
    if (!buckets_.empty() && buckets_.size() >= maxBuckets_ && start > buckets_.back().t + 0.5 * bucketWidth_) {
        compact();
        start = std::floor(s.t / bucketWidth_) * bucketWidth_;
    }
    if (buckets_.empty() || start > buckets_.back().t + 0.5 * bucketWidth_) {
        buckets_.push_back(Bucket{start, r.v, r.v});
    } else {
        Bucket& b = buckets_.back();
        for (int c = 0; c < kChannels; ++c) {
            b.lo[c] = std::min(b.lo[c], r.v[c]);
            b.hi[c] = std::max(b.hi[c], r.v[c]);
        }
    }
    lastT_ = s.t;
    ++total_;
}

void TraceBuffer::compact()
{
    bucketWidth_ *= 2.0;
    std::size_t out = 0;
    for (std::size_t i = 0; i < buckets_.size();) {
        Bucket merged = buckets_[i];
        merged.t = std::floor(merged.t / bucketWidth_ + 1e-9) * bucketWidth_;
        std::size_t j = i + 1;
        while (j < buckets_.size() && buckets_[j].t < merged.t + bucketWidth_ - 1e-12) {
            for (int c = 0; c < kChannels; ++c) {
                merged.lo[c] = std::min(merged.lo[c], buckets_[j].lo[c]);
                merged.hi[c] = std::max(merged.hi[c], buckets_[j].hi[c]);
            }
            ++j;
        }
        buckets_[out++] = merged;
        i = j;
    }
    buckets_.resize(out);
}

QPointF TraceBuffer::recentPoint(Channel c, std::size_t i) const
{
    const Row& r = rowAt(i);
    return {r.t, static_cast<double>(r.v[static_cast<int>(c)])};
}

QPointF TraceBuffer::wholePoint(Channel c, std::size_t i) const
{
    const Bucket& b = buckets_[i / 2];
    const int k = static_cast<int>(c);
    // min at the bucket's start, max half-way: the curve zig-zags through the bucket's envelope.
    if (i % 2 == 0) return {b.t, static_cast<double>(b.lo[k])};
    return {b.t + 0.5 * bucketWidth_, static_cast<double>(b.hi[k])};
}

std::size_t TraceBuffer::lowerBound(double t) const
{
    // Times are increasing: bisection.
    std::size_t a = 0, z = count_;
    while (a < z) {
        const std::size_t m = (a + z) / 2;
        if (rowAt(m).t < t)
            a = m + 1;
        else
            z = m;
    }
    return a;
}

void TraceBuffer::decimate(Channel c, double t0, double t1, int columns, std::vector<QPointF>& out) const
{
    out.clear();
    if (count_ == 0 || !(t1 > t0) || columns < 1) return;
    const int k = static_cast<int>(c);
    const double width = (t1 - t0) / columns;  // s per column
    auto push = [&](std::size_t lo, std::size_t hi) {
        const Row& a = rowAt(std::min(lo, hi));
        out.emplace_back(a.t, static_cast<double>(a.v[k]));
        if (lo != hi) {
            const Row& b = rowAt(std::max(lo, hi));
            out.emplace_back(b.t, static_cast<double>(b.v[k]));
        }
    };
    std::size_t i = lowerBound(t0);
    if (i > 0) push(i - 1, i - 1);  // the sample before the left edge
    while (i < count_) {
        const Row& first = rowAt(i);
        if (first.t > t1) {
            push(i, i);  // the sample after the right edge ends the line
            break;
        }
        // Rows up to the column's right boundary; the bound is a time, so the scan is one compare.
        double column = std::clamp(std::floor((first.t - t0) / width), 0.0, columns - 1.0);
        auto columnEnd = [&](double col) { return col + 1.0 >= columns ? t1 : t0 + (col + 1.0) * width; };
        double end = columnEnd(column);
        // The division and the boundary can round apart by one ulp: the boundary decides.
        while (first.t >= end && column + 1.0 < columns) end = columnEnd(++column);
        std::size_t lo = i, hi = i;
        float vlo = first.v[k], vhi = vlo;
        std::size_t j = i + 1;
        for (; j < count_; ++j) {
            const Row& r = rowAt(j);
            if (r.t >= end && !(column + 1.0 >= columns && r.t <= t1)) break;
            const float v = r.v[k];
            if (v < vlo) {
                vlo = v;
                lo = j;
            } else if (v > vhi) {
                vhi = v;
                hi = j;
            }
        }
        push(lo, hi);
        i = j;
    }
    // A live window ends at the newest sample, not at its last column's extreme.
    if (i == count_ && !out.empty() && out.back().x() < rowAt(count_ - 1).t) push(count_ - 1, count_ - 1);
}

bool TraceBuffer::range(Channel c, double t0, double t1, bool whole, double& lo, double& hi) const
{
    const int k = static_cast<int>(c);
    bool any = false;
    float l = 0.0f, h = 0.0f;
    if (whole) {
        for (const Bucket& b : buckets_) {
            if (b.t + bucketWidth_ < t0 || b.t > t1) continue;
            if (!any) {
                l = b.lo[k];
                h = b.hi[k];
                any = true;
            } else {
                l = std::min(l, b.lo[k]);
                h = std::max(h, b.hi[k]);
            }
        }
    } else {
        for (std::size_t i = lowerBound(t0); i < count_; ++i) {
            const Row& r = rowAt(i);
            if (r.t > t1) break;
            if (!any) {
                l = h = r.v[k];
                any = true;
            } else {
                l = std::min(l, r.v[k]);
                h = std::max(h, r.v[k]);
            }
        }
    }
    if (any) {
        lo = l;
        hi = h;
    }
    return any;
}

}  // namespace hsmc::ui
