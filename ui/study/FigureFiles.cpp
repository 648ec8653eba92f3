// SPDX-License-Identifier: MIT
#include "FigureFiles.h"

#include <qwt_plot.h>

#include <QBuffer>
#include <QSvgGenerator>

#include <cmath>

namespace hsmc::ui::figure {

QFont font(double pt, bool bold)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(pt);
    f.setBold(bold);
    return f;
}

QwtText text(const QString& s, double pt)
{
    QwtText t(s);
    t.setFont(font(pt));
    return t;
}

void styleForPrint(QwtPlot& plot)
{
    for (const auto axis : {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::YRight}) {
        plot.setAxisFont(axis, font(9));
        QwtText t = plot.axisTitle(axis);
        t.setFont(font(9.5));
        plot.setAxisTitle(axis, t);
    }
    QwtText t = plot.title();
    t.setFont(font(10.5));
    plot.setTitle(t);
}

QImage image(const StudyFigureSize& size, const Painter& paint)
{
    QImage img(size.widthPx, size.heightPx, QImage::Format_ARGB32);
    const int dotsPerMeter = static_cast<int>(std::lround(size.dpi / 0.0254));
    img.setDotsPerMeterX(dotsPerMeter);
    img.setDotsPerMeterY(dotsPerMeter);
    img.fill(Qt::white);
    QPainter painter(&img);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    paint(painter, QRectF(0, 0, size.widthPx, size.heightPx));
    painter.end();
    return img;
}

QByteArray png(const StudyFigureSize& size, const Painter& paint)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image(size, paint).save(&buffer, "PNG");
    return bytes;
}

QByteArray svg(const StudyFigureSize& size, const QString& title, const QString& description, const Painter& paint)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setTitle(title);
    generator.setDescription(description);
    generator.setResolution(static_cast<int>(std::lround(size.dpi)));
    generator.setSize(QSize(size.widthPx, size.heightPx));
    generator.setViewBox(QRectF(0, 0, size.widthPx, size.heightPx));
    QPainter painter(&generator);
    paint(painter, QRectF(0, 0, size.widthPx, size.heightPx));
    painter.end();
    return bytes;
}

QRectF titled(QPainter& painter, const QRectF& rect, const QString& title)
{
    const double h = rect.height() * 0.08;
    painter.fillRect(rect, Qt::white);
    painter.setFont(font(12, true));
    painter.setPen(Qt::black);
    painter.drawText(QRectF(rect.left(), rect.top(), rect.width(), h), Qt::AlignCenter, title);
    return QRectF(rect.left(), rect.top() + h, rect.width(), rect.height() - h);
}

}  // namespace hsmc::ui::figure
