// SPDX-License-Identifier: MIT
#include "PlotExport.h"

#include "io/SafeFile.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

#include <cmath>
#include <functional>

namespace hsmc::ui {

namespace {
QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}

void render(QwtPlot* plot, QPainter* painter, const QRectF& rect)
{
    QwtPlotRenderer r;
    // The export is for a paper or a slide: a white background, no widget frames.
    // The page is filled white first; the widgets' own (themed, often grey) backgrounds are left out.
    r.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    r.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, true);
    r.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    r.setLayoutFlag(QwtPlotRenderer::FrameWithScales, true);
    r.render(plot, painter, rect);
}

/// Opens path through io::SafeFile, lets paint() draw on a painter of the right device for the
/// format, and commits. paint gets the painter and the target rectangle in device units.
bool paintTo(const QString& path, const ImageExportOptions& o, QString* error,
             const std::function<void(QPainter&, const QRectF&, double dpi)>& paint)
{
    auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1 was NOT saved: %2").arg(native(path), why);
        return false;
    };
    // SafeFile's own messages already name the path and say it was not saved.
    auto failFile = [&](const io::SafeFile& f) {
        if (error) *error = f.errorString();
        return false;
    };
    const QString format = imageFormat(path);
    if (format.isEmpty()) return fail(QStringLiteral("the name must end in .png, .svg or .pdf"));
    const QSize px = o.pixels();
    if (px.width() < 16 || px.height() < 16 || px.width() > 20000 || px.height() > 20000)
        return fail(QStringLiteral("the size %1 × %2 px is outside 16 … 20000 px").arg(px.width()).arg(px.height()));
    io::SafeFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return failFile(file);

    if (format == QLatin1String("png")) {
        QImage image(px, QImage::Format_ARGB32);
        if (image.isNull())
            return fail(QStringLiteral("not enough memory for %1 × %2 px").arg(px.width()).arg(px.height()));
        const int dpm = static_cast<int>(std::lround(o.dpi / 0.0254));
        image.setDotsPerMeterX(dpm);
        image.setDotsPerMeterY(dpm);
        image.fill(Qt::white);
        {
            QPainter painter(&image);
            paint(painter, QRectF(0, 0, px.width(), px.height()), o.dpi);
        }
        if (!image.save(&file, "PNG"))
            return file.failed() ? failFile(file) : fail(QStringLiteral("PNG encoding failed"));
    } else if (format == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(px);
        svg.setViewBox(QRectF(0, 0, px.width(), px.height()));
        svg.setResolution(o.dpi);
        svg.setTitle(QFileInfo(path).completeBaseName());
        svg.setDescription(QStringLiteral("HSMC Lab"));
        QPainter painter;
        if (!painter.begin(&svg)) return fail(QStringLiteral("the SVG generator did not start"));
        painter.fillRect(QRectF(0, 0, px.width(), px.height()), Qt::white);
        paint(painter, QRectF(0, 0, px.width(), px.height()), o.dpi);
        painter.end();
    } else {
        QPdfWriter pdf(&file);
        pdf.setCreator(QStringLiteral("HSMC Lab"));
        pdf.setTitle(QFileInfo(path).completeBaseName());
        pdf.setResolution(o.dpi);
        pdf.setPageSize(QPageSize(o.millimetres(), QPageSize::Millimeter, QString(), QPageSize::ExactMatch));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
        QPainter painter;
        if (!painter.begin(&pdf)) return fail(QStringLiteral("the PDF writer did not start"));
        const QRectF page(0, 0, pdf.width(), pdf.height());
        painter.fillRect(page, Qt::white);
        paint(painter, page, o.dpi);
        painter.end();
    }
    // The SVG and PDF writers do not report a failed write: SafeFile remembers it, and commit()
    // keeps the old file.
    if (!file.commit()) return failFile(file);
    return true;
}
}  // namespace

QString imageFormat(const QString& path)
{
    const QString s = QFileInfo(path).suffix().toLower();
    return s == QLatin1String("png") || s == QLatin1String("svg") || s == QLatin1String("pdf") ? s : QString();
}

bool exportPlot(QwtPlot* plot, const QString& path, const ImageExportOptions& options, QString* error)
{
    if (!plot) {
        if (error) *error = QStringLiteral("there is no plot to export");
        return false;
    }
    return paintTo(path, options, error, [plot](QPainter& p, const QRectF& r, double) { render(plot, &p, r); });
}

bool exportDashboard(const QList<DashboardCell>& cells, const QString& title, const QStringList& columnTitles,
                     const QString& path, const ImageExportOptions& options, QString* error)
{
    if (cells.isEmpty()) {
        if (error) *error = QStringLiteral("there are no plots to export");
        return false;
    }
    int rows = 0, columns = 0;
    for (const DashboardCell& c : cells) {
        rows = std::max(rows, c.row + 1);
        columns = std::max(columns, c.column + 1);
    }
    return paintTo(path, options, error, [&](QPainter& p, const QRectF& page, double dpi) {
        // Text sizes in points, converted with the export's resolution: the same look at any size.
        const double pt = dpi / 72.0;
        QFont titleFont = p.font();
        titleFont.setPixelSize(std::max(8, static_cast<int>(std::lround(12.0 * pt))));
        titleFont.setBold(true);
        QFont columnFont = titleFont;
        columnFont.setPixelSize(std::max(7, static_cast<int>(std::lround(10.0 * pt))));
        const double margin = 6.0 * pt;
        const qsizetype cut = title.indexOf(QLatin1Char('\n'));
        const QString heading = cut < 0 ? title : title.left(cut);
        const QString notes = cut < 0 ? QString() : title.mid(cut + 1);
        const double textW = page.width() - 2 * margin;
        const double headingH = QFontMetricsF(titleFont).height() * 1.5;
        const double notesH =
            notes.isEmpty()
                ? 0.0
                : QFontMetricsF(columnFont).boundingRect(QRectF(0, 0, textW, 1e6), Qt::TextWordWrap, notes).height() +
                      QFontMetricsF(columnFont).height() * 0.3;
        const double titleH = headingH + notesH;
        const double columnH = columnTitles.isEmpty() ? 0.0 : QFontMetricsF(columnFont).height() * 1.4;

        p.save();
        p.setPen(Qt::black);
        p.setFont(titleFont);
        p.drawText(QRectF(page.left() + margin, page.top(), textW, headingH), Qt::AlignLeft | Qt::AlignVCenter,
                   heading);
        if (!notes.isEmpty()) {
            p.setFont(columnFont);
            p.drawText(QRectF(page.left() + margin, page.top() + headingH, textW, notesH),
                       Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, notes);
        }
        const double gridTop = page.top() + titleH + columnH;
        const double cellW = (page.width() - 2 * margin) / columns;
        const double cellH = (page.bottom() - margin - gridTop) / rows;
        p.setFont(columnFont);
        for (int c = 0; c < columns && c < columnTitles.size(); ++c)
            p.drawText(QRectF(page.left() + margin + c * cellW, page.top() + titleH, cellW, columnH), Qt::AlignCenter,
                       columnTitles[c]);
        p.restore();
        for (const DashboardCell& c : cells) {
            const QRectF r(page.left() + margin + c.column * cellW, gridTop + c.row * cellH, cellW, cellH);
            render(c.plot, &p, r.adjusted(2 * pt, 2 * pt, -2 * pt, -2 * pt));
        }
    });
}

}  // namespace hsmc::ui
