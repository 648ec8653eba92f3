// SPDX-License-Identifier: MIT
#pragma once
// ReferenceTrace: a finished (or paused) run of one lane kept as a reference — the "ghost" the
// plots draw under the live curves, so a run before a tuning and the run after it can be compared
// at a glance. GUI thread only, like the TraceBuffer it is made from.
//
// It is a decimated copy, never the buffer itself: per signal of the buffer's catalogue, the
// whole-run min/max buckets before the recent window (at most 2·4096 points) and the recent
// window reduced to `columns` min/max columns (at most 2·columns + 3 points), in time order. The
// envelope of a chattering u is kept (each column keeps its extremes). Memory: at most
// (2·4096 + 2·columns + 3) · 16 bytes per signal — with the default 4096 columns and the cart
// double pendulum's 21 signals, 5.5 MB per lane at most, whatever the run's length (a run
// shorter than the recent window has no bucket part: 2.8 MB).
// Signals are looked up by id, so a reference stays drawable when the rows change.
#include "TraceBuffer.h"

#include "sim/Signals.h"

#include <QPointF>

#include <cstddef>
#include <string_view>
#include <vector>

namespace hsmc::ui {

class ReferenceTrace {
public:
    static constexpr int kColumns = 4096;

    /// The run in `buffer` as it is now; empty when the buffer is.
    [[nodiscard]] static ReferenceTrace fromBuffer(const TraceBuffer& buffer, int columns = kColumns);

    [[nodiscard]] bool empty() const { return points_.empty(); }
    /// The time of the run's last sample, s.
    [[nodiscard]] double endTime() const { return tEnd_; }
    [[nodiscard]] const std::vector<core::SignalInfo>& catalog() const { return catalog_; }
    /// The index of a signal id in catalog(), or −1.
    [[nodiscard]] int signalIndex(std::string_view id) const { return core::findSignal(catalog_, id); }
    /// The points of a signal (index into catalog()), in time order.
    [[nodiscard]] const std::vector<QPointF>& points(int signal) const;
    /// Every point of every signal (for the memory bound).
    [[nodiscard]] std::size_t pointCount() const;
    /// min/max of a signal over t in [t0, t1]; false when no point lies there.
    bool range(int signal, double t0, double t1, double& lo, double& hi) const;

private:
    std::vector<core::SignalInfo> catalog_;
    std::vector<std::vector<QPointF>> points_;  // per signal
    double tEnd_ = 0.0;
};

}  // namespace hsmc::ui
