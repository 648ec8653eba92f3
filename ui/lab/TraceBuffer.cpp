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
        ring_[(head_ + count_) % ring_.size()] = r;
        ++count_;
    } else {
        ring_[head_] = r;
        head_ = (head_ + 1) % ring_.size();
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
        // Times are increasing: find the first row at or after t0 by bisection.
        std::size_t a = 0, z = count_;
        while (a < z) {
            const std::size_t m = (a + z) / 2;
            if (rowAt(m).t < t0)
                a = m + 1;
            else
                z = m;
        }
        for (std::size_t i = a; i < count_; ++i) {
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
