// SPDX-License-Identifier: MIT
#pragma once
// A tuning's figures for files, rendered offscreen through QwtPlotRenderer like StudyFigures:
// the convergence (the best cost so far against the evaluation, every evaluation a faint point,
// the cost axis logarithmic when it spans more than two decades; beside it the best so far after
// the first population, zoomed) and, for a two-objective tuning,
// the Pareto scatter (every evaluation grey, the non-dominated front highlighted, the paper's
// gains marked). GUI thread only; needs a QApplication (offscreen will do).
#include "FigureFiles.h"

#include "tune/Tuner.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <utility>

namespace hsmc::ui {

struct TuneParetoAxes {
    QString x;  ///< objective 1's title
    QString y;  ///< objective 2's title
    /// The paper's gains on the same objectives (same draws), when known.
    std::optional<std::pair<double, double>> paper;
};

class TuneFigures {
public:
    [[nodiscard]] static QByteArray convergencePng(const core::TuneResult& r, const QString& title,
                                                   const StudyFigureSize& size = {1800, 650, 150.0});
    [[nodiscard]] static QByteArray convergenceSvg(const core::TuneResult& r, const QString& title,
                                                   const StudyFigureSize& size = {1800, 650, 150.0});
    /// Needs r.pareto (a two-objective tuning).
    [[nodiscard]] static QByteArray paretoPng(const core::TuneResult& r, const TuneParetoAxes& axes,
                                              const QString& title, const StudyFigureSize& size = {1200, 900, 150.0});
    [[nodiscard]] static QByteArray paretoSvg(const core::TuneResult& r, const TuneParetoAxes& axes,
                                              const QString& title, const StudyFigureSize& size = {1200, 900, 150.0});
};

}  // namespace hsmc::ui
