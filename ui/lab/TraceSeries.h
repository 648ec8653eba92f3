// SPDX-License-Identifier: MIT
#pragma once
// TraceSeries: one signal of a TraceBuffer as Qwt series data, read in place — the recent ring
// when the panel shows the last N seconds, the min/max buckets for the whole run.
//
// For the recent window the panel calls prepare() before each replot: the 10 000 samples of a
// 10 s window then reach Qwt as the min and max of each pixel column (~2 per column), because
// mapping every raw point through a virtual sample() call was the largest single cost of a
// frame. The reduced points are used only while the plot's x-range is the one they were made for
// (Qwt reports it through setRectOfInterest before it paints); a zoom or pan shows the raw ring
// until the next frame. GUI thread only, like the buffer.
#include "TraceBuffer.h"

#include <QPointF>
#include <QRectF>

#include <qwt_series_data.h>

#include <vector>

namespace hsmc::ui {

class TraceSeries final : public QwtSeriesData<QPointF> {
public:
    /// signal: an index into buffer's catalog(); window: the panel's time window in s (0 = the
    /// whole run), read at every call so a change of window needs no new series.
    TraceSeries(const TraceBuffer* buffer, int signal, const double* window);

    size_t size() const override;
    QPointF sample(size_t i) const override;
    /// The panel sets the scales itself (no autoscale), so a cheap, conservative rectangle is enough.
    QRectF boundingRect() const override;
    void setRectOfInterest(const QRectF& rect) override;

    /// Reduces the recent window over [x0, x1] to `columns` pixel columns (no-op for the whole run
    /// or when there are fewer samples than 4 per column).
    void prepare(double x0, double x1, int columns);
    /// min/max of the reduced points over [x0, x1] — the same as the raw samples' there, since
    /// each column keeps its extremes. False when not reduced or nothing lies there.
    bool reducedRange(double& lo, double& hi) const;
    /// The samples behind the curve (not the reduced points a frame draws).
    [[nodiscard]] std::size_t sourceSize() const;
    [[nodiscard]] int signal() const { return signal_; }

private:
    [[nodiscard]] bool whole() const { return *window_ <= 0.0; }
    [[nodiscard]] bool reduced() const;

    const TraceBuffer* buffer_;
    int signal_;
    const double* window_;
    std::vector<QPointF> points_;
    bool valid_ = false;
    double x0_ = 0.0, x1_ = 0.0;
    double roiX0_ = 0.0, roiX1_ = 0.0;
};

}  // namespace hsmc::ui
