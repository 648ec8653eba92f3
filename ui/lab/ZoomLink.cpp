// SPDX-License-Identifier: MIT
#include "ZoomLink.h"

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
// Two ranges differ when an end moved by more than rounding: the scales round-trip through
// Qwt's scale engine, which may move an end by an ulp or so.
bool differs(double a0, double a1, double b0, double b1)
{
    const double tol = 1e-9 * std::max({1.0, std::abs(b0), std::abs(b1), std::abs(b1 - b0)});
    return std::abs(a0 - b0) > tol || std::abs(a1 - b1) > tol;
}
}  // namespace

void ZoomLink::setRows(int rows)
{
    rows_.assign(static_cast<std::size_t>(std::max(rows, 0)), Row{});
    frozenX_ = false;
    armed_ = false;
}

void ZoomLink::resume()
{
    frozenX_ = false;
    for (Row& r : rows_) r.user = false;
}

bool ZoomLink::observe(int row, double x0, double x1, double y0, double y1)
{
    if (!armed_ || row < 0 || row >= rows()) return false;
    bool changed = false;
    if (differs(x0, x1, lastX0_, lastX1_)) {
        frozenX_ = true;
        frozenX0_ = x0;
        frozenX1_ = x1;
        changed = true;
    }
    Row& r = rows_[static_cast<std::size_t>(row)];
    if (differs(y0, y1, r.y0, r.y1)) {
        r.user = true;
        r.userY0 = y0;
        r.userY1 = y1;
        changed = true;
    }
    return changed;
}

std::pair<double, double> ZoomLink::xRange(double tLast, double window) const
{
    if (frozenX_) return {frozenX0_, frozenX1_};
    if (window > 0.0) {
        const double x1 = std::max(tLast, window);
        return {x1 - window, x1};
    }
    return {0.0, std::max(tLast, 1.0)};
}

std::pair<double, double> ZoomLink::yRange(int row) const
{
    const Row& r = rows_.at(static_cast<std::size_t>(row));
    return r.user ? std::pair{r.userY0, r.userY1} : std::pair{r.y0, r.y1};
}

void ZoomLink::setX(double x0, double x1)
{
    lastX0_ = x0;
    lastX1_ = x1;
    armed_ = true;
}

void ZoomLink::setY(int row, double y0, double y1)
{
    Row& r = rows_.at(static_cast<std::size_t>(row));
    r.y0 = y0;
    r.y1 = y1;
}

}  // namespace hsmc::ui
