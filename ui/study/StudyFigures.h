// SPDX-License-Identifier: MIT
#pragma once
// A study's figures for files, rendered offscreen through QwtPlotRenderer (as the paper's
// figures are, ui/report/FigureRenderer): for a grid, one metric as three maps side by side —
// lane 0 | lane 1 | lane 1 − lane 0 (HRSMC | HRFSMC | HRFSMC − HRSMC), the first two on one colour
// scale; for Monte-Carlo, histograms of settling time and RMS u over the last second, the lanes
// overlaid. GUI thread only (QwtPlot is a widget); needs a QApplication (offscreen will do).
#include "FigureFiles.h"
#include "study/StudyRunner.h"

#include <QByteArray>
#include <QImage>

#include <vector>

namespace hsmc::ui {

class StudyFigures {
public:
    /// The three maps of metric m over a grid study's results (any order; missing cells transparent).
    [[nodiscard]] static QImage mapImage(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                         core::StudyMetric m, const StudyFigureSize& size = {});
    [[nodiscard]] static QByteArray mapPng(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                           core::StudyMetric m, const StudyFigureSize& size = {});
    [[nodiscard]] static QByteArray mapSvg(const core::StudySpec& s, const std::vector<core::CellResult>& results,
                                           core::StudyMetric m, const StudyFigureSize& size = {});
    /// The Monte-Carlo histograms.
    [[nodiscard]] static QByteArray distributionsPng(const core::StudySpec& s,
                                                     const std::vector<core::CellResult>& results,
                                                     const StudyFigureSize& size = {});
    [[nodiscard]] static QByteArray distributionsSvg(const core::StudySpec& s,
                                                     const std::vector<core::CellResult>& results,
                                                     const StudyFigureSize& size = {});
};

}  // namespace hsmc::ui
