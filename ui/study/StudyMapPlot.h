// SPDX-License-Identifier: MIT
#pragma once
// One robustness map: a QwtPlot with a QwtPlotSpectrogram of one metric of one lane (or the paired
// difference lane 1 − lane 0) over a study's 2-D grid (a 1-D grid is drawn as one row), cells not
// yet computed left transparent; the paper's nominal point marked; the study's guides
// (core::studyGuides: c_i0, the singular lambda_1) drawn as dashed lines; a colour bar with the
// metric's unit. Used live by the lab's Robustness window and offscreen by `hsmc-cli study` to
// write maps (FigureRenderer-style, through QwtPlotRenderer: PNG and SVG).
#include "study/StudyRunner.h"

#include <qwt_plot.h>

#include <QFont>
#include <QPointF>

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace hsmc::ui {

class StudyMapPlot : public QwtPlot {
    Q_OBJECT
public:
    /// lane: which lane to show, or -1 for the difference lane 1 − lane 0.
    explicit StudyMapPlot(QWidget* parent = nullptr);
    ~StudyMapPlot() override;
    void setStudy(const core::StudySpec& spec, int lane, core::StudyMetric metric);
    void setMetric(core::StudyMetric metric);
    /// Adds (or replaces) a cell's result; the map repaints at most at the frame rate.
    void addResult(const core::CellResult& cell);
    void addResults(const std::vector<core::CellResult>& cells);
    void clearResults();
    /// The colour range; shared by side-by-side maps so one colour means one value. Unset: from the data.
    void setColourRange(std::optional<std::pair<double, double>> range);
    [[nodiscard]] std::pair<double, double> dataRange() const;
    /// The cell under a point in canvas pixels, or nullopt.
    [[nodiscard]] std::optional<std::size_t> cellAt(const QPointF& canvasPos) const;
    /// The value the next paint draws at cell index (NaN: nothing): what the last refresh put in
    /// the raster, a result or a coarse cell's stand-in. Lets the benchmark see what is on screen.
    [[nodiscard]] double shownValue(std::size_t index) const;
    /// Repaints now instead of at the next frame (an offscreen figure renders right after this).
    void refreshNow();
    /// The lane shown (-1: the difference) and the metric.
    [[nodiscard]] int lane() const;
    [[nodiscard]] core::StudyMetric metric() const;

signals:
    /// A click on a computed cell.
    void cellClicked(std::size_t index);

private:
    void rebuild();
    [[nodiscard]] QFont labelFont() const;
    void refresh();
    void clickedAt(const QPointF& plotPos);

    struct Private;
    std::unique_ptr<Private> d;
};

}  // namespace hsmc::ui
