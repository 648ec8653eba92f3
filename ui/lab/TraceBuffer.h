// SPDX-License-Identifier: MIT
#pragma once
// TraceBuffer: the GUI-owned plot memory of one controller (one lane). GUI thread only: it is
// filled from SimulationBridge::drain() on the frame timer and read by the plot curves when
// they repaint on that same thread, so it needs no locking.
//
// It keeps two views of the same samples, both bounded in memory:
// - the recent window: a ring of the last `windowSeconds` of raw samples (every Ts), for the
//   scrolling "last N seconds" plots;
// - the whole run: min/max buckets of a fixed time width. When the bucket count reaches its
//   limit, neighbouring buckets are merged and the width doubles, so an hour-long run costs the
//   same memory as a ten-second one and a chattering u still shows its envelope (min and max of
//   each bucket are both drawn).
#include "sim/Sample.h"

#include <QPointF>
#include <QRectF>

#include <array>
#include <cstddef>
#include <vector>

namespace hsmc::ui {

/// What a curve can show of a sample. Positions are x1, x3, x5 (state entries 0, 2, 4).
enum class Channel : int { X1 = 0, X3, X5, U, S1, S2, S3, Sn, Count };
inline constexpr int kChannels = static_cast<int>(Channel::Count);

class TraceBuffer {
public:
    /// windowSeconds: the length of the recent window, s; ts: the sample period, s.
    explicit TraceBuffer(double windowSeconds = 10.0, double ts = 1e-3, std::size_t maxBuckets = 4096);

    /// Resizes the recent window (keeps the newest samples that fit).
    void configure(double windowSeconds, double ts);
    void clear();
    void add(const core::Sample& s);

    [[nodiscard]] bool empty() const { return count_ == 0; }
    [[nodiscard]] double lastTime() const { return lastT_; }
    [[nodiscard]] std::size_t totalAdded() const { return total_; }

    /// Recent window: number of raw points and point i (oldest first) of a channel.
    [[nodiscard]] std::size_t recentSize() const { return count_; }
    [[nodiscard]] QPointF recentPoint(Channel c, std::size_t i) const;

    /// Whole run: 2 points per bucket (min then max, at the bucket's time).
    [[nodiscard]] std::size_t wholeSize() const { return 2 * buckets_.size(); }
    [[nodiscard]] QPointF wholePoint(Channel c, std::size_t i) const;
    [[nodiscard]] double bucketWidth() const { return bucketWidth_; }

    /// The recent window of a channel over t in [t0, t1] reduced to what `columns` pixel columns
    /// can show: per column its min and max sample, in time order (one point if they coincide),
    /// plus the nearest sample outside each edge so the line enters and leaves the window. The
    /// extremes are kept exactly, so the drawn envelope is the raw one. Replaces `out`'s content.
    void decimate(Channel c, double t0, double t1, int columns, std::vector<QPointF>& out) const;

    /// min/max of a channel over t in [t0, t1], from the recent window (whole = false) or the
    /// buckets; returns false when no point lies there.
    bool range(Channel c, double t0, double t1, bool whole, double& lo, double& hi) const;

    [[nodiscard]] static double value(const core::Sample& s, Channel c);

private:
    struct Row {
        double t;
        std::array<float, kChannels> v;
    };
    struct Bucket {
        double t;
        std::array<float, kChannels> lo, hi;
    };
    // No modulo: the index is at most 2·size − 1, and a division per point showed in the profile.
    [[nodiscard]] const Row& rowAt(std::size_t i) const
    {
        std::size_t k = head_ + i;
        if (k >= ring_.size()) k -= ring_.size();
        return ring_[k];
    }
    [[nodiscard]] std::size_t lowerBound(double t) const;  // first recent row with time ≥ t
    void compact();

    std::vector<Row> ring_;
    std::size_t head_ = 0, count_ = 0;
    std::vector<Bucket> buckets_;
    std::size_t maxBuckets_;
    double bucketWidth_;
    double initialBucketWidth_;
    double lastT_ = 0.0;
    std::size_t total_ = 0;
};

}  // namespace hsmc::ui
