// SPDX-License-Identifier: MIT
#pragma once
// The raster behind a StudyMapPlot: one value per cell of a study's grid (NaN = not yet computed,
// drawn transparent), looked up by plot coordinates. Its own QwtRasterData rather than
// QwtMatrixRasterData because a study axis may be log-spaced: a cell spans from the midpoint to
// its neighbours (geometric midpoints on a log axis), which a uniform matrix cannot express.
// GUI thread only (the spectrogram reads it while rendering on that thread).
#include "study/StudySpec.h"

#include <qwt_interval.h>
#include <qwt_raster_data.h>

#include <QRectF>

#include <cstddef>
#include <optional>
#include <vector>

namespace hsmc::ui {

class StudyRaster : public QwtRasterData {
public:
    /// x: the first axis's points; y: the second's, or empty for a 1-D grid (drawn on y ∈ [0, 1]).
    void setAxes(const std::vector<double>& x, const std::vector<double>& y, bool xLog, bool yLog);
    /// Sets every cell to NaN.
    void clear();
    void setValue(std::size_t cell, double v);
    [[nodiscard]] double valueOf(std::size_t cell) const { return values_.at(cell); }
    [[nodiscard]] std::size_t cells() const { return values_.size(); }
    /// The z range the colours span.
    void setZInterval(double lo, double hi) { z_ = QwtInterval(lo, hi); }
    /// The cell containing plot point (x, y), or nullopt outside the grid.
    [[nodiscard]] std::optional<std::size_t> cellAt(double x, double y) const;

    QwtInterval interval(Qt::Axis axis) const override;
    /// One cell, when both axes are linear (evenly spaced cells): the spectrogram then looks up
    /// one value per cell and widens the image to the screen, rather than one (two searches) per
    /// screen pixel — a repaint costs the grid's size, not the window's. Log axes: none (their
    /// cells differ in width, so they are looked up per pixel).
    QRectF pixelHint(const QRectF& area) const override;
    double value(double x, double y) const override;

private:
    // Cell boundaries along one axis: points.size() + 1 values, increasing.
    static std::vector<double> edgesOf(const std::vector<double>& points, bool log);
    static std::optional<std::size_t> slot(const std::vector<double>& edges, double v);

    std::vector<double> xEdges_, yEdges_;
    std::size_t nx_ = 0, ny_ = 1;
    bool evenCells_ = false;  // both axes linear
    std::vector<double> values_;
    QwtInterval z_{0.0, 1.0};
};

}  // namespace hsmc::ui
