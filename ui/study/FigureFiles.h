// SPDX-License-Identifier: MIT
#pragma once
// What the figures for files share: their fonts, and painting one onto a PNG or an SVG of a given
// size (StudyFigures, TuneFigures). GUI thread only.
#include <QByteArray>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QString>

#include <qwt_text.h>

#include <functional>

class QwtPlot;

namespace hsmc::ui {

struct StudyFigureSize {
    int widthPx = 1800;
    int heightPx = 600;
    double dpi = 150.0;
};

namespace figure {

using Painter = std::function<void(QPainter&, const QRectF&)>;

[[nodiscard]] QFont font(double pt, bool bold = false);
[[nodiscard]] QwtText text(const QString& s, double pt);
/// Print sizes for a plot's axes and title.
void styleForPrint(QwtPlot& plot);
[[nodiscard]] QImage image(const StudyFigureSize& size, const Painter& paint);
[[nodiscard]] QByteArray png(const StudyFigureSize& size, const Painter& paint);
/// description: the SVG's <desc>, e.g. "HSMC Lab, hsmc-cli study".
[[nodiscard]] QByteArray svg(const StudyFigureSize& size, const QString& title, const QString& description,
                             const Painter& paint);
/// Paints title across the top of rect; returns the rest of rect.
QRectF titled(QPainter& painter, const QRectF& rect, const QString& title);

}  // namespace figure
}  // namespace hsmc::ui
