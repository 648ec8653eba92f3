// SPDX-License-Identifier: MIT
#pragma once
// PlotExport: one Qwt plot, or a grid of them (the dashboard), to PNG, SVG or PDF through
// QwtPlotRenderer, written through io::SafeFile (a failed export leaves an old file untouched;
// a device or FIFO is written in place).
//
// GUI thread only (the plots are widgets).
#include "ImageExportOptions.h"

#include <QList>
#include <QString>
#include <QStringList>

class QwtPlot;

namespace hsmc::ui {

/// A plot of the dashboard at (row, column) of its grid.
struct DashboardCell {
    QwtPlot* plot = nullptr;
    int row = 0;
    int column = 0;
};

/// The format from the file name's suffix: "png", "svg" or "pdf"; empty for anything else.
[[nodiscard]] QString imageFormat(const QString& path);

/// Renders one plot to path (format from the suffix). False with *error naming the path and the
/// reason on failure (an old file is left as it was).
bool exportPlot(QwtPlot* plot, const QString& path, const ImageExportOptions& options, QString* error = nullptr);

/// Renders every cell into one image/page: a title band, column titles over the grid, and each
/// plot in its cell. The title's first line is the heading; further lines (e.g. the gains that
/// differ from the paper) go under it in a smaller font, wrapped to the page's width.
bool exportDashboard(const QList<DashboardCell>& cells, const QString& title, const QStringList& columnTitles,
                     const QString& path, const ImageExportOptions& options, QString* error = nullptr);

}  // namespace hsmc::ui
