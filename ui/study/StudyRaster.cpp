// SPDX-License-Identifier: MIT
#include "StudyRaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hsmc::ui {

std::vector<double> StudyRaster::edgesOf(const std::vector<double>& points, bool log)
{
    std::vector<double> edges;
    if (points.empty()) return edges;
    if (points.size() == 1) {
        // A single point still needs a width to be seen; ±0.5 of itself (or 1) is as good as any.
        const double h = points[0] != 0.0 ? 0.5 * std::abs(points[0]) : 0.5;
        return {points[0] - h, points[0] + h};
    }
    auto mid = [log](double a, double b) { return log ? std::sqrt(a * b) : 0.5 * (a + b); };
    edges.reserve(points.size() + 1);
    // The outer edges mirror the first and last inner edge, so the end cells are as wide as their neighbours.
    const double first = mid(points[0], points[1]);
    edges.push_back(log ? points[0] * points[0] / first : 2.0 * points[0] - first);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) edges.push_back(mid(points[i], points[i + 1]));
    const double last = edges.back();
    const double p = points.back();
    edges.push_back(log ? p * p / last : 2.0 * p - last);
    return edges;
}

void StudyRaster::setAxes(const std::vector<double>& x, const std::vector<double>& y, bool xLog, bool yLog)
{
    xEdges_ = edgesOf(x, xLog);
    yEdges_ = y.empty() ? std::vector<double>{0.0, 1.0} : edgesOf(y, yLog);
    nx_ = x.size();
    ny_ = y.empty() ? 1 : y.size();
    evenCells_ = !xLog && !yLog;
    values_.assign(nx_ * ny_, std::numeric_limits<double>::quiet_NaN());
}

void StudyRaster::clear()
{
    std::fill(values_.begin(), values_.end(), std::numeric_limits<double>::quiet_NaN());
}

void StudyRaster::setValue(std::size_t cell, double v)
{
    if (cell < values_.size()) values_[cell] = v;
}

std::optional<std::size_t> StudyRaster::slot(const std::vector<double>& edges, double v)
{
    if (edges.size() < 2 || !(v >= edges.front()) || !(v <= edges.back())) return std::nullopt;
    const auto it = std::upper_bound(edges.begin(), edges.end(), v);
    const auto i = static_cast<std::size_t>(std::distance(edges.begin(), it));
    // v == the last edge belongs to the last cell.
    return std::min(i == 0 ? 0 : i - 1, edges.size() - 2);
}

std::optional<std::size_t> StudyRaster::cellAt(double x, double y) const
{
    const auto ix = slot(xEdges_, x);
    const auto iy = slot(yEdges_, y);
    if (!ix || !iy) return std::nullopt;
    return *iy * nx_ + *ix;
}

QwtInterval StudyRaster::interval(Qt::Axis axis) const
{
    switch (axis) {
        case Qt::XAxis:
            return xEdges_.size() < 2 ? QwtInterval() : QwtInterval(xEdges_.front(), xEdges_.back());
        case Qt::YAxis:
            return QwtInterval(yEdges_.front(), yEdges_.back());
        case Qt::ZAxis:
            return z_;
    }
    return {};
}

QRectF StudyRaster::pixelHint(const QRectF&) const
{
    if (!evenCells_ || nx_ == 0 || xEdges_.size() < 2 || yEdges_.size() < 2) return {};
    // Anchored at the grid's corner: Qwt aligns its image pixels to this rectangle.
    const double w = (xEdges_.back() - xEdges_.front()) / static_cast<double>(nx_);
    const double h = (yEdges_.back() - yEdges_.front()) / static_cast<double>(ny_);
    return QRectF(xEdges_.front(), yEdges_.front(), w, h);
}

double StudyRaster::value(double x, double y) const
{
    const auto c = cellAt(x, y);
    return c ? values_[*c] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace hsmc::ui
