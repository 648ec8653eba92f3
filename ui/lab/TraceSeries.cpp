// SPDX-License-Identifier: MIT
#include "TraceSeries.h"

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

TraceSeries::TraceSeries(const TraceBuffer* buffer, int signal, const double* window)
    : buffer_(buffer), signal_(signal), window_(window)
{
}

size_t TraceSeries::size() const
{
    if (reduced()) return points_.size();
    return sourceSize();
}

QPointF TraceSeries::sample(size_t i) const
{
    if (reduced()) return points_[i];
    return whole() ? buffer_->wholePoint(signal_, i) : buffer_->recentPoint(signal_, i);
}

QRectF TraceSeries::boundingRect() const
{
    if (sourceSize() == 0) return {1.0, 1.0, -2.0, -2.0};  // invalid: nothing to show
    const QPointF first = whole() ? buffer_->wholePoint(signal_, 0) : buffer_->recentPoint(signal_, 0);
    return {first.x(), -1e300, buffer_->lastTime() - first.x(), 2e300};
}

void TraceSeries::setRectOfInterest(const QRectF& rect)
{
    roiX0_ = rect.left();
    roiX1_ = rect.right();
}

void TraceSeries::prepare(double x0, double x1, int columns)
{
    valid_ = false;
    if (whole() || columns < 1 || buffer_->recentSize() <= 4 * static_cast<std::size_t>(columns)) return;
    buffer_->decimate(signal_, x0, x1, columns, points_);
    x0_ = x0;
    x1_ = x1;
    valid_ = true;
}

bool TraceSeries::reducedRange(double& lo, double& hi) const
{
    if (!valid_) return false;
    bool any = false;
    for (const QPointF& p : points_) {
        if (p.x() < x0_ || p.x() > x1_) continue;
        lo = any ? std::min(lo, p.y()) : p.y();
        hi = any ? std::max(hi, p.y()) : p.y();
        any = true;
    }
    return any;
}

std::size_t TraceSeries::sourceSize() const
{
    return whole() ? buffer_->wholeSize() : buffer_->recentSize();
}

bool TraceSeries::reduced() const
{
    if (!valid_ || whole()) return false;
    const double tol = 1e-9 * std::max(1.0, std::abs(x1_ - x0_));
    return std::abs(roiX0_ - x0_) <= tol && std::abs(roiX1_ - x1_) <= tol;
}

}  // namespace hsmc::ui
