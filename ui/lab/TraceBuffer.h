// SPDX-License-Identifier: MIT
#pragma once
// TraceBuffer: the GUI-owned plot memory of one controller (one lane). GUI thread only: it is
// filled from SimulationBridge::drain() on the frame timer and read by the plot curves when
// they repaint on that same thread, so it needs no locking.
//
// It stores every signal of the plant's catalogue (core/sim/Signals.h: states, u and its parts,
// the surfaces, eta, the disturbances), addressed by the signal's index in that catalogue, as
// floats. A plot row names the signals it shows; nothing here knows which ones those are, so a
// new signal or plant needs no change in this class.
//
// It keeps two views of the same samples, both bounded in memory:
// - the recent window: a ring of the last `windowSeconds` of raw samples (every Ts), for the
//   scrolling "last N seconds" plots; stored in blocks of 64 rows, signal after signal within a
//   block, so a curve's scan reads runs of 64 consecutive floats and a new sample writes into one
//   block (a layout by rows made every scan step a cache line; one by signals made every sample
//   touch a page per signal);
// - the whole run: min/max buckets of a fixed time width. When the bucket count reaches its
//   limit, neighbouring buckets are merged and the width doubles, so an hour-long run costs the
//   same memory as a ten-second one and a chattering u still shows its envelope (min and max of
//   each bucket are both drawn).
// Memory: (8 + 4·signals) bytes per ring row and (8 + 8·signals) per bucket; for the cart double
// pendulum (24 signals, the true plant's u_applied, d_eff and D included) a 10 s window at 1 kHz is
// 1.0 MB and the 4096 buckets 0.8 MB.
// The ring holds at most kMaxRecentRows rows (27 MB for the cart): a window of more samples than
// that (600 s at 10 µs is 6·10⁷) keeps, for every `recentStride()` samples, two rows — the
// minimum of each signal at the group's first time and its maximum at its last — so the window
// is still its full length and its envelope is the raw one, at a coarser time step.
#include "sim/Sample.h"
#include "sim/Signals.h"

#include <QPointF>

#include <cstddef>
#include <vector>

namespace hsmc::ui {

class TraceBuffer {
public:
    /// signals: what a sample carries (the plant's catalogue); windowSeconds: the length of the
    /// recent window, s; ts: the sample period, s; maxBuckets: the whole-run view's bound.
    explicit TraceBuffer(std::vector<core::SignalInfo> list = {}, double windowSeconds = 10.0, double ts = 1e-3,
                         std::size_t maxBuckets = 4096);

    /// Replaces the signals (a new plant); drops every sample.
    void setSignals(std::vector<core::SignalInfo> list);
    [[nodiscard]] const std::vector<core::SignalInfo>& catalog() const { return signals_; }
    [[nodiscard]] int signalCount() const { return static_cast<int>(signals_.size()); }
    /// The index of a signal id ("x1", "u", "Sn", …) in catalog(), or −1.
    [[nodiscard]] int signalIndex(std::string_view id) const { return core::findSignal(signals_, id); }

    /// Resizes the recent window (keeps the newest samples that fit).
    void configure(double windowSeconds, double ts);
    void clear();
    void add(const core::Sample& s);

    [[nodiscard]] bool empty() const { return count_ == 0; }
    [[nodiscard]] double lastTime() const { return lastT_; }
    [[nodiscard]] std::size_t totalAdded() const { return total_; }

    /// The most rows the recent window holds, whatever its length and sample period.
    static constexpr std::size_t kMaxRecentRows = 262144;
    /// Samples per pair of rows in the recent window: 1 keeps every sample as a row.
    [[nodiscard]] std::size_t recentStride() const { return stride_; }
    /// Recent window: number of rows and row i (oldest first) of signal `signal`.
    [[nodiscard]] std::size_t recentSize() const { return count_; }
    [[nodiscard]] QPointF recentPoint(int signal, std::size_t i) const;

    /// Whole run: 2 points per bucket (min then max, at the bucket's time).
    [[nodiscard]] std::size_t wholeSize() const { return 2 * bucketT_.size(); }
    [[nodiscard]] QPointF wholePoint(int signal, std::size_t i) const;
    [[nodiscard]] double bucketWidth() const { return bucketWidth_; }

    /// The recent window of a signal over t in [t0, t1] reduced to what `columns` pixel columns
    /// can show: per column its min and max sample, in time order (one point if they coincide),
    /// plus the nearest sample outside each edge so the line enters and leaves the window. The
    /// extremes are kept exactly, so the drawn envelope is the raw one. Replaces `out`'s content.
    void decimate(int signal, double t0, double t1, int columns, std::vector<QPointF>& out) const;

    /// The recent window's row nearest to time t: its time and signal's value there; false when
    /// the window is empty or t lies outside it (by more than one sample period).
    bool nearest(int signal, double t, double& tRow, double& value) const;

    /// min/max of a signal over t in [t0, t1], from the recent window (whole = false) or the
    /// buckets; returns false when no point lies there.
    bool range(int signal, double t0, double t1, bool whole, double& lo, double& hi) const;

private:
    // No modulo: the index is at most 2·capacity − 1, and a division per point showed in the profile.
    [[nodiscard]] std::size_t slot(std::size_t i) const
    {
        std::size_t k = head_ + i;
        if (k >= capacity_) k -= capacity_;
        return k;
    }
    static constexpr std::size_t kBlock = 64;  // rows per block of the recent window
    /// Where signal `signal` of ring slot k is in values_.
    [[nodiscard]] std::size_t at(std::size_t signal, std::size_t k) const
    {
        return ((k / kBlock) * n_ + signal) * kBlock + k % kBlock;
    }
    [[nodiscard]] std::size_t lowerBound(double t) const;  // first recent row with time ≥ t
    void pushRow(double t, const float* v);                // appends one row to the ring
    void compact();

    std::vector<core::SignalInfo> signals_;
    std::size_t n_ = 0;  // signals_.size()
    // Recent window: times_[k] and, for signal c, values_[at(c, k)] (the last block may be partly unused).
    std::vector<double> times_;
    std::vector<float> values_;
    std::size_t capacity_ = 0;
    std::size_t head_ = 0, count_ = 0;
    std::vector<float> scratch_;  // one sample's values, reused by add()
    // A group of `stride_` samples being reduced to its min/max rows (stride_ > 1 only).
    std::size_t stride_ = 1, pending_ = 0;
    double pendingT0_ = 0.0;
    std::vector<float> pendingLo_, pendingHi_;
    // Where each signal's double is in a core::Sample (from core::signalValue itself, probed once
    // per catalogue), or −1 to ask signalValue each time: add() then copies instead of calling.
    std::vector<std::ptrdiff_t> offsets_;
    // Whole run: bucket b starts at bucketT_[b]; its signal c spans bucketLo_/Hi_[b·n_ + c].
    std::vector<double> bucketT_;
    std::vector<float> bucketLo_, bucketHi_;
    std::size_t maxBuckets_;
    double bucketWidth_;
    double initialBucketWidth_;
    double windowSeconds_ = 10.0, ts_ = 1e-3;
    double lastT_ = 0.0;
    std::size_t total_ = 0;
};

}  // namespace hsmc::ui
