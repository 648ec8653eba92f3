// SPDX-License-Identifier: MIT
#include "LabExporter.h"

#include "LabDocument.h"
#include "PlotExport.h"
#include "PlotPanel.h"
#include "RunRecorder.h"

#include "widgets/Palette.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>

namespace hsmc::ui {

namespace {
QString withSuffix(QString path, const QString& suffix)
{
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffix;
    return path;
}
QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}
}  // namespace

LabExporter::LabExporter(const LabPrompts& prompts, RunRecorder& recorder, const PlotPanel& plots,
                         const LabDocument& document, QObject* parent)
    : QObject(parent), prompts_(prompts), recorder_(recorder), plots_(plots), document_(document)
{
}

QString LabExporter::imageFilter()
{
    return tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
}

// ---- CSV ----------------------------------------------------------------------------------

void LabExporter::exportRunCsvDialog()
{
    const QString file = document_.file();
    const QString base = file.isEmpty() ? QStringLiteral("run") : QFileInfo(file).completeBaseName();
    const QString path =
        withSuffix(prompts_.file(tr("Export run to CSV"), tr("CSV (*.csv)"), true, base + QStringLiteral("-trace.csv")),
                   QStringLiteral("csv"));
    if (!path.isEmpty()) exportRunCsv(path);
}

bool LabExporter::exportRunCsv(const QString& path)
{
    if (recorder_.count() == 0 && recorder_.error().isEmpty()) {
        prompts_.warn(tr("Export run to CSV"), tr("Nothing to export yet: run or step the simulation first."));
        return false;
    }
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = recorder_.exportCsv(path, document_.info(), &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        prompts_.warn(tr("Export run to CSV"), tr("The run was not exported.\n\n%1").arg(error));
        return false;
    }
    emit message(recorder_.rolled()
                     ? tr("Exported %1 — the recording rolled: the last %2 samples per controller, t = %3 … %4 s")
                           .arg(native(path))
                           .arg(recorder_.count())
                           .arg(recorder_.firstTime(), 0, 'f', 1)
                           .arg(recorder_.lastTime(), 0, 'f', 1)
                     : tr("Exported %1 (%2 samples per controller)").arg(native(path)).arg(recorder_.count()),
                 8000);
    return true;
}

void LabExporter::saveRunAsPresetDialog()
{
    const QString file = document_.file();
    const QString base = file.isEmpty() ? QStringLiteral("run") : QFileInfo(file).completeBaseName();
    const QString path = withSuffix(
        prompts_.file(tr("Save run as preset"), LabDocument::presetFilter(), true, base + QStringLiteral("-run.json")),
        QStringLiteral("json"));
    if (!path.isEmpty()) saveRunAsPreset(path);
}

bool LabExporter::saveRunAsPreset(const QString& path)
{
    const QString title = tr("Save run as preset");
    if (recorder_.count() == 0 && recorder_.events().empty()) {
        prompts_.warn(title, tr("Nothing to save yet: run or step the simulation first."));
        return false;
    }
    if (!recorder_.eventsComplete()) {
        prompts_.warn(title, tr("This run has more edits than the recording keeps (%1), so no preset would replay it "
                                "exactly; nothing was saved.")
                                 .arg(RunRecorder::kMaxEdits));
        return false;
    }
    io::PresetInfo info{QFileInfo(path).completeBaseName(),
                        tr("A run recorded in HSMC Lab from %1: its starting values and its %n edit(s) and kick(s)",
                           nullptr, static_cast<int>(recorder_.events().size()))
                            .arg(document_.displayName())};
    QString error;
    if (!io::savePreset(path, io::PresetDocument{recorder_.scenario(), info, recorder_.events(), document_.plots()},
                        &error)) {
        prompts_.warn(title, tr("The run was not saved.\n\n%1").arg(error));
        return false;
    }
    emit message(tr("Saved the run as %1: its starting values and %n event(s); hsmc-cli run --preset replays it",
                    nullptr, static_cast<int>(recorder_.events().size()))
                     .arg(native(path)),
                 8000);
    return true;
}

// ---- images -------------------------------------------------------------------------------

void LabExporter::exportPlotDialog(QwtPlot* plot)
{
    const QString path = withSuffix(prompts_.file(tr("Export plot"), imageFilter(), true, QStringLiteral("plot.png")),
                                    QStringLiteral("png"));
    if (path.isEmpty()) return;
    ImageExportOptions o = imageOptions_;
    if (!prompts_.imageOptions(o, plots_.plotName(plot))) return;
    imageOptions_ = o;
    exportPlotImage(plot, path, o);
}

void LabExporter::exportDashboardDialog()
{
    const QString path =
        withSuffix(prompts_.file(tr("Export the dashboard"), imageFilter(), true, QStringLiteral("dashboard.png")),
                   QStringLiteral("png"));
    if (path.isEmpty()) return;
    ImageExportOptions o = imageOptions_;
    if (o.size.width() < 250 && o.unit == ImageExportOptions::Unit::Millimetres) o.size = {297.0, 210.0};  // A4
    if (!prompts_.imageOptions(o, tr("the dashboard"))) return;
    exportDashboardImage(path, o);
}

bool LabExporter::exportPlotImage(QwtPlot* plot, const QString& path, const ImageExportOptions& options)
{
    QString error;
    if (!exportPlot(plot, path, options, &error)) {
        prompts_.warn(tr("Export plot"), tr("The plot was not exported.\n\n%1").arg(error));
        return false;
    }
    emit message(tr("Exported %1").arg(native(path)), 6000);
    return true;
}

bool LabExporter::exportDashboardImage(const QString& path, const ImageExportOptions& options)
{
    // The heading names the preset; the line under it the gains that make it differ from the paper.
    const QString title = tr("%1 — t = %2 s\n%3")
                              .arg(document_.displayName())
                              .arg(recorder_.lastTime(), 0, 'f', 2)
                              .arg(document_.changesFromPaper());
    const QString a = plots_.laneName(0), b = plots_.laneName(1);
    const QStringList columns = plots_.overlay() ? QStringList{tr("%1 (%2) and %3 (%4)")
                                                                   .arg(a, palette::colourName(plots_.laneColour(0)), b,
                                                                        palette::colourName(plots_.laneColour(1)))}
                                                 : QStringList{a, b};
    QString error;
    if (!exportDashboard(plots_.dashboardCells(), title, columns, path, options, &error)) {
        prompts_.warn(tr("Export the dashboard"), tr("The dashboard was not exported.\n\n%1").arg(error));
        return false;
    }
    emit message(tr("Exported %1").arg(native(path)), 6000);
    return true;
}

}  // namespace hsmc::ui
