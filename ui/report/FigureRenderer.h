// SPDX-License-Identifier: MIT
#pragma once
// One figure of the paper: a quantity against time as (a) the whole run and (b) a zoom window,
// several controllers overlaid, rendered by an offscreen QwtPlot through QwtPlotRenderer.
// GUI thread only (QwtPlot is a widget); needs a QApplication (the offscreen platform will do).
#include <QByteArray>
#include <QColor>
#include <QImage>
#include <QString>
#include <QVector>

#include <vector>

namespace hsmc::report {

struct FigureSeries {
    QString label;  ///< legend text
    QColor color;
    QVector<double> t;  ///< s
    QVector<double> y;  ///< in the figure's y unit
};

struct FigureSpec {
    QString title;   ///< caption above both panels
    QString yTitle;  ///< y axis title with its unit, e.g. "x1 = q1 − π/2 [rad]"
    std::vector<FigureSeries> series;
    double zoomFrom = 2.0, zoomTo = 3.0;  ///< s, panel (b)
};

struct FigureSize {
    int widthPx = 1800;  ///< PNG width; the SVG has the same size in pixels at `dpi`
    int heightPx = 700;
    double dpi = 150.0;  ///< sets the physical size, hence how big fonts and lines are
};

[[nodiscard]] QImage renderFigureImage(const FigureSpec& spec, const FigureSize& size);
[[nodiscard]] QByteArray renderFigurePng(const FigureSpec& spec, const FigureSize& size);
[[nodiscard]] QByteArray renderFigureSvg(const FigureSpec& spec, const FigureSize& size);

}  // namespace hsmc::report
