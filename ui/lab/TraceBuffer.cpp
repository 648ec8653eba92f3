// SPDX-License-Identifier: MIT
#include "TraceBuffer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace hsmc::ui {

namespace {
// The first whole-run bucket is 4 ms wide: 10 s of run fit in 2500 buckets before the first merge.
constexpr double kInitialBucketWidth = 0.004;

static_assert(std::is_trivially_copyable_v<core::Sample>, "a sample is probed as bytes");

// The byte offset of each signal's value in a Sample, found by asking core::signalValue of a
// sample whose every double-sized slot holds its own number; −1 for a value not stored as a
// double (signalValue computes it). The mapping stays core's: nothing here restates it.
std::vector<std::ptrdiff_t> probeOffsets(const std::vector<core::SignalInfo>& list)
{
    constexpr std::size_t kSlots = sizeof(core::Sample) / sizeof(double);
    core::Sample probe{};
    auto* bytes = reinterpret_cast<unsigned char*>(&probe);
    for (std::size_t i = 0; i < kSlots; ++i) {
        const double marker = 1.0e6 + static_cast<double>(i);
        std::memcpy(bytes + i * sizeof(double), &marker, sizeof marker);
    }
    std::vector<std::ptrdiff_t> offsets;
    for (const core::SignalInfo& info : list) {
        const double v = core::signalValue(probe, info);
        const double slot = v - 1.0e6;
        const bool stored = slot >= 0.0 && slot < static_cast<double>(kSlots) && slot == std::floor(slot);
        offsets.push_back(stored ? static_cast<std::ptrdiff_t>(slot) * static_cast<std::ptrdiff_t>(sizeof(double))
                                 : -1);
    }
    return offsets;
}
}  // namespace

TraceBuffer::TraceBuffer(std::vector<core::SignalInfo> list, double windowSeconds, double ts, std::size_t maxBuckets)
    : maxBuckets_(std::max<std::size_t>(maxBuckets, 16)),
      bucketWidth_(kInitialBucketWidth),
      initialBucketWidth_(kInitialBucketWidth)
{
    windowSeconds_ = windowSeconds;
    ts_ = ts;
    setSignals(std::move(list));
}

void TraceBuffer::setSignals(std::vector<core::SignalInfo> list)
{
    signals_ = std::move(list);
    n_ = signals_.size();
    scratch_.assign(n_, 0.0f);
    pendingLo_.assign(n_, 0.0f);
    pendingHi_.assign(n_, 0.0f);
    offsets_ = probeOffsets(signals_);
    capacity_ = 0;  // forces configure() to reallocate for the new signal count
    times_.clear();
    values_.clear();
    clear();
    bucketT_.reserve(maxBuckets_);
    bucketLo_.reserve(maxBuckets_ * n_);
    bucketHi_.reserve(maxBuckets_ * n_);
    configure(windowSeconds_, ts_);
}

void TraceBuffer::configure(double windowSeconds, double ts)
{
    windowSeconds_ = windowSeconds;
    ts_ = ts;
    const double w = std::clamp(windowSeconds, 0.1, 600.0);
    const double dt = std::clamp(ts, 1e-5, 1.0);
    // A few samples of slack so the window's left edge is always covered. Past kMaxRecentRows,
    // groups of `stride` samples become two rows each (their min and max), so the whole window
    // still fits.
    const double raw = std::ceil(w / dt) + 8.0;
    const double maxRows = static_cast<double>(kMaxRecentRows - 16);
    const std::size_t stride = raw <= maxRows ? 1 : static_cast<std::size_t>(std::ceil(2.0 * raw / maxRows));
    const auto want = stride == 1 ? static_cast<std::size_t>(raw)
                                  : 2 * static_cast<std::size_t>(std::ceil(raw / static_cast<double>(stride))) + 8;
    pending_ = 0;
    stride_ = stride;
    if (want == capacity_) return;
    std::vector<double> times(want);
    std::vector<float> values((want + kBlock - 1) / kBlock * kBlock * n_);  // whole blocks
    const std::size_t keep = std::min(count_, want);
    for (std::size_t i = 0; i < keep; ++i) {
        const std::size_t from = slot(count_ - keep + i);
        times[i] = times_[from];
        for (std::size_t c = 0; c < n_; ++c)
            values[((i / kBlock) * n_ + c) * kBlock + i % kBlock] = values_[at(c, from)];
    }
    times_ = std::move(times);
    values_ = std::move(values);
    capacity_ = want;
    head_ = 0;
    count_ = keep;
}

void TraceBuffer::clear()
{
    head_ = 0;
    count_ = 0;
    pending_ = 0;
    bucketT_.clear();
    bucketLo_.clear();
    bucketHi_.clear();
    bucketWidth_ = initialBucketWidth_;
    lastT_ = 0.0;
    total_ = 0;
}

void TraceBuffer::add(const core::Sample& s)
{
    float* v = scratch_.data();
    const auto* bytes = reinterpret_cast<const unsigned char*>(&s);
    for (std::size_t c = 0; c < n_; ++c) {
        double x;
        if (offsets_[c] >= 0)
            std::memcpy(&x, bytes + offsets_[c], sizeof x);
        else
            x = core::signalValue(s, signals_[c]);
        v[c] = static_cast<float>(x);
    }

    // Recent window: every sample a row, or a group's min and max as two rows.
    if (stride_ == 1) {
        pushRow(s.t, v);
    } else {
        if (pending_ == 0) {
            pendingT0_ = s.t;
            std::copy_n(v, n_, pendingLo_.data());
            std::copy_n(v, n_, pendingHi_.data());
        } else {
            for (std::size_t c = 0; c < n_; ++c) {
                pendingLo_[c] = std::min(pendingLo_[c], v[c]);
                pendingHi_[c] = std::max(pendingHi_[c], v[c]);
            }
        }
        if (++pending_ == stride_) {
            pushRow(pendingT0_, pendingLo_.data());
            pushRow(s.t, pendingHi_.data());
            pending_ = 0;
        }
    }

    // Whole run: extend the last bucket or open a new one (merging pairs first when full).
    double start = std::floor(s.t / bucketWidth_) * bucketWidth_;
    if (!bucketT_.empty() && bucketT_.size() >= maxBuckets_ && start > bucketT_.back() + 0.5 * bucketWidth_) {
        compact();
        start = std::floor(s.t / bucketWidth_) * bucketWidth_;
    }
    if (bucketT_.empty() || start > bucketT_.back() + 0.5 * bucketWidth_) {
        bucketT_.push_back(start);
        bucketLo_.insert(bucketLo_.end(), v, v + n_);
        bucketHi_.insert(bucketHi_.end(), v, v + n_);
    } else {
        float* lo = bucketLo_.data() + (bucketT_.size() - 1) * n_;
        float* hi = bucketHi_.data() + (bucketT_.size() - 1) * n_;
        for (std::size_t c = 0; c < n_; ++c) {
            lo[c] = std::min(lo[c], v[c]);
            hi[c] = std::max(hi[c], v[c]);
        }
    }
    lastT_ = s.t;
    ++total_;
}

void TraceBuffer::pushRow(double t, const float* v)
{
    if (capacity_ == 0) return;
    // Full: the new row overwrites the oldest.
    std::size_t k;
    if (count_ < capacity_) {
        k = slot(count_);
        ++count_;
    } else {
        k = head_;
        if (++head_ == capacity_) head_ = 0;
    }
    times_[k] = t;
    float* row = values_.data() + at(0, k);
    for (std::size_t c = 0; c < n_; ++c) row[c * kBlock] = v[c];
}

void TraceBuffer::compact()
{
    bucketWidth_ *= 2.0;
    std::size_t out = 0;
    for (std::size_t i = 0; i < bucketT_.size();) {
        const double t = std::floor(bucketT_[i] / bucketWidth_ + 1e-9) * bucketWidth_;
        // Bucket `out` (≤ i) takes bucket i and every later one that falls in the same width.
        std::copy_n(bucketLo_.begin() + static_cast<std::ptrdiff_t>(i * n_), n_,
                    bucketLo_.begin() + static_cast<std::ptrdiff_t>(out * n_));
        std::copy_n(bucketHi_.begin() + static_cast<std::ptrdiff_t>(i * n_), n_,
                    bucketHi_.begin() + static_cast<std::ptrdiff_t>(out * n_));
        float* lo = bucketLo_.data() + out * n_;
        float* hi = bucketHi_.data() + out * n_;
        std::size_t j = i + 1;
        while (j < bucketT_.size() && bucketT_[j] < t + bucketWidth_ - 1e-12) {
            const float* jlo = bucketLo_.data() + j * n_;
            const float* jhi = bucketHi_.data() + j * n_;
            for (std::size_t c = 0; c < n_; ++c) {
                lo[c] = std::min(lo[c], jlo[c]);
                hi[c] = std::max(hi[c], jhi[c]);
            }
            ++j;
        }
        bucketT_[out++] = t;
        i = j;
    }
    bucketT_.resize(out);
    bucketLo_.resize(out * n_);
    bucketHi_.resize(out * n_);
}

QPointF TraceBuffer::recentPoint(int signal, std::size_t i) const
{
    const std::size_t k = slot(i);
    return {times_[k], static_cast<double>(values_[at(static_cast<std::size_t>(signal), k)])};
}

QPointF TraceBuffer::wholePoint(int signal, std::size_t i) const
{
    const std::size_t b = i / 2;
    const std::size_t k = b * n_ + static_cast<std::size_t>(signal);
    // min at the bucket's start, max half-way: the curve zig-zags through the bucket's envelope.
    if (i % 2 == 0) return {bucketT_[b], static_cast<double>(bucketLo_[k])};
    return {bucketT_[b] + 0.5 * bucketWidth_, static_cast<double>(bucketHi_[k])};
}

bool TraceBuffer::nearest(int signal, double t, double& tRow, double& value) const
{
    if (count_ == 0 || signal < 0 || static_cast<std::size_t>(signal) >= n_) return false;
    const double first = times_[slot(0)], last = times_[slot(count_ - 1)];
    const double slack = ts_ * static_cast<double>(stride_);
    if (t < first - slack || t > last + slack) return false;
    std::size_t i = std::min(lowerBound(t), count_ - 1);
    if (i > 0 && t - times_[slot(i - 1)] < times_[slot(i)] - t) --i;
    tRow = times_[slot(i)];
    value = values_[at(static_cast<std::size_t>(signal), slot(i))];
    return true;
}

std::size_t TraceBuffer::lowerBound(double t) const
{
    // Times are increasing: bisection.
    std::size_t a = 0, z = count_;
    while (a < z) {
        const std::size_t m = (a + z) / 2;
        if (times_[slot(m)] < t)
            a = m + 1;
        else
            z = m;
    }
    return a;
}

void TraceBuffer::decimate(int signal, double t0, double t1, int columns, std::vector<QPointF>& out) const
{
    out.clear();
    if (count_ == 0 || !(t1 > t0) || columns < 1) return;
    const auto sig = static_cast<std::size_t>(signal);
    const auto v = [&](std::size_t k) { return values_[at(sig, k)]; };
    const double width = (t1 - t0) / columns;  // s per column
    auto push = [&](std::size_t lo, std::size_t hi) {
        const std::size_t a = slot(std::min(lo, hi));
        out.emplace_back(times_[a], static_cast<double>(v(a)));
        if (lo != hi) {
            const std::size_t b = slot(std::max(lo, hi));
            out.emplace_back(times_[b], static_cast<double>(v(b)));
        }
    };
    std::size_t i = lowerBound(t0);
    if (i > 0) push(i - 1, i - 1);  // the sample before the left edge
    while (i < count_) {
        const std::size_t first = slot(i);
        const double tFirst = times_[first];
        if (tFirst > t1) {
            push(i, i);  // the sample after the right edge ends the line
            break;
        }
        // Rows up to the column's right boundary; the bound is a time, so the scan is one compare.
        double column = std::clamp(std::floor((tFirst - t0) / width), 0.0, columns - 1.0);
        auto columnEnd = [&](double col) { return col + 1.0 >= columns ? t1 : t0 + (col + 1.0) * width; };
        double end = columnEnd(column);
        // The division and the boundary can round apart by one ulp: the boundary decides.
        while (tFirst >= end && column + 1.0 < columns) end = columnEnd(++column);
        const bool lastColumn = column + 1.0 >= columns;
        std::size_t lo = i, hi = i;
        float vlo = v(first), vhi = vlo;
        std::size_t j = i + 1;
        // The hot loop: the slot k and the value's address advance by one; both are recomputed
        // only where the ring wraps or a block ends.
        std::size_t k = first;
        const float* p = &values_[at(sig, k)];
        for (; j < count_; ++j) {
            if (++k == capacity_) k = 0;
            if (k % kBlock == 0)
                p = &values_[at(sig, k)];
            else
                ++p;
            const double t = times_[k];
            if (t >= end && !(lastColumn && t <= t1)) break;
            const float x = *p;
            if (x < vlo) {
                vlo = x;
                lo = j;
            } else if (x > vhi) {
                vhi = x;
                hi = j;
            }
        }
        push(lo, hi);
        i = j;
    }
    // A live window ends at the newest sample, not at its last column's extreme.
    if (i == count_ && !out.empty() && out.back().x() < times_[slot(count_ - 1)]) push(count_ - 1, count_ - 1);
}

bool TraceBuffer::range(int signal, double t0, double t1, bool whole, double& lo, double& hi) const
{
    bool any = false;
    float l = 0.0f, h = 0.0f;
    if (whole) {
        const auto c = static_cast<std::size_t>(signal);
        for (std::size_t b = 0; b < bucketT_.size(); ++b) {
            if (bucketT_[b] + bucketWidth_ < t0 || bucketT_[b] > t1) continue;
            const float blo = bucketLo_[b * n_ + c], bhi = bucketHi_[b * n_ + c];
            if (!any) {
                l = blo;
                h = bhi;
                any = true;
            } else {
                l = std::min(l, blo);
                h = std::max(h, bhi);
            }
        }
    } else {
        const auto sig = static_cast<std::size_t>(signal);
        for (std::size_t i = lowerBound(t0); i < count_; ++i) {
            const std::size_t k = slot(i);
            if (times_[k] > t1) break;
            const float x = values_[at(sig, k)];
            if (!any) {
                l = h = x;
                any = true;
            } else {
                l = std::min(l, x);
                h = std::max(h, x);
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
