// SPDX-License-Identifier: MIT
#pragma once
// A study's plots (its maps side by side, or its distributions) as one PNG or SVG: a heading
// band, a title over each plot, each plot drawn by QwtPlotRenderer on white. Written through
// io::SafeFile, so a failed export leaves an old file as it was. GUI thread only.
#include <QList>
#include <QString>
#include <QStringList>

class QwtPlot;

namespace hsmc::ui {

/// The format is the suffix's (.png or .svg). False with *error naming the path and the reason.
bool exportStudyPlots(const QList<QwtPlot*>& plots, const QStringList& titles, const QString& heading,
                      const QString& path, QString* error = nullptr);

}  // namespace hsmc::ui
