// SPDX-License-Identifier: MIT
#pragma once
// LabExporter: what the lab writes besides presets — the run as CSV (from the RunRecorder) and
// images of one plot or of the whole dashboard (PlotExport). It asks for the file and the image
// size through LabPrompts, shows failures there (naming the file and the reason; an old file is
// left as it was), and reports success as a status line (message()). It holds no widget: it reads
// the plots of the panel it is given. GUI thread only.
#include "ImageExportOptions.h"
#include "LabPrompts.h"

#include <QObject>
#include <QString>

class QwtPlot;

namespace hsmc::ui {

class LabDocument;
class PlotPanel;
class RunRecorder;

class LabExporter : public QObject {
    Q_OBJECT
public:
    /// prompts, recorder, plots and document must outlive the exporter (the window owns them all).
    LabExporter(const LabPrompts& prompts, RunRecorder& recorder, const PlotPanel& plots, const LabDocument& document,
                QObject* parent = nullptr);

    /// The current run as CSV; false (with a warning) on failure or when nothing was recorded.
    bool exportRunCsv(const QString& path);
    /// The current run as a preset: the values it started from and its events (edits and kicks,
    /// by sample), so `hsmc-cli run --preset` replays it exactly; false (with a warning) on failure,
    /// when nothing was recorded or when the run has more events than the recording keeps.
    bool saveRunAsPreset(const QString& path);
    bool exportPlotImage(QwtPlot* plot, const QString& path, const ImageExportOptions& options);
    /// The visible plots under a title (the document's name and the time) and the lanes' names.
    bool exportDashboardImage(const QString& path, const ImageExportOptions& options);

    /// The same, asking for the file (and the size) first.
    void exportRunCsvDialog();
    void saveRunAsPresetDialog();
    void exportPlotDialog(QwtPlot* plot);
    void exportDashboardDialog();

    /// "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)".
    [[nodiscard]] static QString imageFilter();

signals:
    void message(const QString& text, int timeoutMs);

private:
    const LabPrompts& prompts_;
    RunRecorder& recorder_;
    const PlotPanel& plots_;
    const LabDocument& document_;
    ImageExportOptions imageOptions_;  // the last plot export's choice, offered again
};

}  // namespace hsmc::ui
