// SPDX-License-Identifier: MIT
#include "ReferenceTrace.h"

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

ReferenceTrace ReferenceTrace::fromBuffer(const TraceBuffer& buffer, int columns)
{
    ReferenceTrace r;
    if (buffer.empty() || buffer.signalCount() == 0) return r;
    r.catalog_ = buffer.catalog();
    r.tEnd_ = buffer.lastTime();
    const int n = buffer.signalCount();
    r.points_.resize(static_cast<std::size_t>(n));
    // The recent window holds the newest samples at full resolution; the buckets hold the whole
    // run coarser: the buckets for the part before the window, the window decimated after.
    const bool recent = buffer.recentSize() > 0;
    const double windowStart = recent ? buffer.recentPoint(0, 0).x() : r.tEnd_;
    std::vector<QPointF> reduced;
    for (int c = 0; c < n; ++c) {
        std::vector<QPointF>& out = r.points_[static_cast<std::size_t>(c)];
        for (std::size_t i = 0; i < buffer.wholeSize(); ++i) {
            const QPointF p = buffer.wholePoint(c, i);
            if (p.x() >= windowStart) break;
            out.push_back(p);
        }
        if (recent) {
            // decimate() wants a span: a window of one sample is that sample.
            if (r.tEnd_ > windowStart)
                buffer.decimate(c, windowStart, r.tEnd_, std::max(1, columns), reduced);
            else
                reduced.assign(1, buffer.recentPoint(c, 0));
            out.insert(out.end(), reduced.begin(), reduced.end());
        }
        out.shrink_to_fit();
    }
    return r;
}

const std::vector<QPointF>& ReferenceTrace::points(int signal) const
{
    static const std::vector<QPointF> none;
    if (signal < 0 || static_cast<std::size_t>(signal) >= points_.size()) return none;
    return points_[static_cast<std::size_t>(signal)];
}

std::size_t ReferenceTrace::pointCount() const
{
    std::size_t total = 0;
    for (const auto& p : points_) total += p.size();
    return total;
}

bool ReferenceTrace::range(int signal, double t0, double t1, double& lo, double& hi) const
{
    const std::vector<QPointF>& p = points(signal);
    auto it = std::lower_bound(p.begin(), p.end(), t0, [](const QPointF& a, double t) { return a.x() < t; });
    bool any = false;
    for (; it != p.end() && it->x() <= t1; ++it) {
        const double y = it->y();
        if (!std::isfinite(y)) continue;
        lo = any ? std::min(lo, y) : y;
        hi = any ? std::max(hi, y) : y;
        any = true;
    }
    return any;
}

}  // namespace hsmc::ui
