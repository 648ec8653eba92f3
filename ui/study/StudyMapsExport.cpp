// SPDX-License-Identifier: MIT
#include "StudyMapsExport.h"

#include "io/SafeFile.h"

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

#include <functional>

namespace hsmc::ui {

namespace {
constexpr int kPlotPx = 620;  // each plot's width and height in the image
constexpr int kHeadPx = 56;   // the heading band
constexpr int kTitlePx = 36;  // a plot's title line
constexpr int kDpi = 110;     // fonts and lines: a slide-sized picture

void paint(QPainter& p, const QList<QwtPlot*>& plots, const QStringList& titles, const QString& heading)
{
    QFont f = p.font();
    f.setPointSizeF(15);
    f.setBold(true);
    p.setFont(f);
    p.setPen(Qt::black);
    p.drawText(QRectF(0, 0, static_cast<double>(kPlotPx) * static_cast<double>(plots.size()), kHeadPx), Qt::AlignCenter, heading);
    f.setPointSizeF(12);
    p.setFont(f);
    QwtPlotRenderer r;
    r.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    r.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    r.setLayoutFlag(QwtPlotRenderer::FrameWithScales, true);
    for (int i = 0; i < plots.size(); ++i) {
        const double x = static_cast<double>(i) * kPlotPx;
        p.drawText(QRectF(x, kHeadPx, kPlotPx, kTitlePx), Qt::AlignCenter, titles.value(i));
        r.render(plots[i], &p, QRectF(x + 8, kHeadPx + kTitlePx, kPlotPx - 16, kPlotPx - 8));
    }
}
}  // namespace

bool exportStudyPlots(const QList<QwtPlot*>& plots, const QStringList& titles, const QString& heading,
                      const QString& path, QString* error)
{
    auto fail = [&](const QString& why) {
        if (error) *error = QObject::tr("%1 was NOT saved: %2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg"))
        return fail(QObject::tr("the name must end in .png or .svg"));
    if (plots.isEmpty()) return fail(QObject::tr("there is nothing to draw yet"));
    const QSize size(kPlotPx * static_cast<int>(plots.size()), kHeadPx + kTitlePx + kPlotPx);
    io::SafeFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) *error = file.errorString();
        return false;
    }
    if (suffix == QLatin1String("png")) {
        QImage image(size, QImage::Format_ARGB32);
        const int dpm = static_cast<int>(kDpi / 0.0254);
        image.setDotsPerMeterX(dpm);
        image.setDotsPerMeterY(dpm);
        image.fill(Qt::white);
        {
            QPainter p(&image);
            paint(p, plots, titles, heading);
        }
        if (!image.save(&file, "PNG")) {
            if (file.failed()) {
                if (error) *error = file.errorString();
                return false;
            }
            return fail(QObject::tr("PNG encoding failed"));
        }
    } else {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setResolution(kDpi);
        svg.setTitle(heading);
        QPainter p(&svg);
        p.fillRect(QRect(QPoint(0, 0), size), Qt::white);
        paint(p, plots, titles, heading);
    }
    if (!file.commit()) {
        if (error) *error = file.errorString();
        return false;
    }
    return true;
}

}  // namespace hsmc::ui
