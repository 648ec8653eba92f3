// SPDX-License-Identifier: MIT
// LabWindow's files and session: the file actions and the document's signals, what it restores
// at start (window layout, plot options, the scenario, an autosave offered back) and saves when
// it closes, through io::SessionSettings.
#include "LabWindow.h"

#include "EditHistory.h"
#include "LabActions.h"
#include "LabDocument.h"
#include "LabExporter.h"
#include "LabStatusBar.h"
#include "LabToolBar.h"
#include "LabTuning.h"
#include "PlotContextMenu.h"
#include "PlotPanel.h"
#include "PresentationMode.h"
#include "bridge/SimulationBridge.h"
#include "io/SessionSettings.h"
#include "widgets/HelpBrowser.h"

#include <QAction>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hsmc::ui {

namespace {

using PlotRowIds = std::vector<std::vector<std::string>>;

// A choice of the plot rows' signals, as an undo step: undo shows the rows before it.
class PlotRowsCommand final : public QUndoCommand {
public:
    PlotRowsCommand(PlotRowIds before, PlotRowIds after, std::function<void(const PlotRowIds&)> apply)
        : QUndoCommand(QCoreApplication::translate("LabWindow", "choice of plotted signals")),
          before_(std::move(before)),
          after_(std::move(after)),
          apply_(std::move(apply))
    {
    }
    void redo() override { apply_(after_); }
    void undo() override { apply_(before_); }

private:
    PlotRowIds before_, after_;
    std::function<void(const PlotRowIds&)> apply_;
};

}  // namespace

void LabWindow::wireFiles()
{
    document_->setLoader([this](const core::Scenario& s, QString* error) { return loadScenario(s, error); });
    tuning_->history()->setSourceSnapshot([this] { return document_->sourceSnapshot(); });
    connect(actions_->open, &QAction::triggered, this, [this] { document_->openDialog(prompts_); });
    connect(actions_->openFromCsv, &QAction::triggered, this, [this] { document_->openFromCsvDialog(prompts_); });
    connect(actions_, &LabActions::presetRequested, this, [this](const QString& path) {
        if (document_->maybeSave(prompts_)) openPresetFile(path);
    });
    connect(actions_->save, &QAction::triggered, this, [this] { document_->save(prompts_); });
    connect(actions_->saveAs, &QAction::triggered, this, [this] { document_->saveAsDialog(prompts_); });
    connect(actions_->exportCsv, &QAction::triggered, exporter_, &LabExporter::exportRunCsvDialog);
    connect(actions_->saveRun, &QAction::triggered, exporter_, &LabExporter::saveRunAsPresetDialog);
    connect(actions_->exportDashboard, &QAction::triggered, exporter_, &LabExporter::exportDashboardDialog);
    connect(plotMenus_, &PlotContextMenu::exportPlotRequested, exporter_, &LabExporter::exportPlotDialog);
    connect(plotMenus_, &PlotContextMenu::exportDashboardRequested, exporter_, &LabExporter::exportDashboardDialog);

    // The plot rows' signals: chosen in a plot's menu (an unsaved edit), or read from a preset.
    connect(document_, &LabDocument::plotsLoaded, plots_, &PlotPanel::chooseRows);
    // A choice is undoable like any edit (pushing it applies it).
    connect(plotMenus_, &PlotContextMenu::rowsChosen, this, [this](const PlotRowIds& rows) {
        tuning_->history()->stack()->push(new PlotRowsCommand(plots_->chosenRows(), rows, [this](const PlotRowIds& r) {
            plots_->chooseRows(r);
            document_->setPlots(plots_->chosenRows());
        }));
    });
    connect(document_, &LabDocument::modifiedChanged, this, &QWidget::setWindowModified);
    connect(document_, &LabDocument::titleChanged, this, &QWidget::setWindowTitle);
    connect(document_, &LabDocument::message, status_, &QStatusBar::showMessage);
    connect(exporter_, &LabExporter::message, status_, &QStatusBar::showMessage);
    connect(document_, &LabDocument::autosaveFailed, this,
            [this](const QString& error) { status_->showMessage(tr("Autosave failed: %1").arg(error), 10000); });
}

void LabWindow::startSession(bool restoreScenario, bool offerWithoutBlocking)
{
    // The session file goes through io::SessionSettings: a failed write keeps the old file and
    // says so; a hand-edited value that is not what it should be is reported, not guessed.
    const auto settings = io::SessionSettings::open();
    QSettings& s = *settings;
    QStringList problems;
    QString problem;
    auto note = [&problems, &problem] {
        if (!problem.isEmpty()) problems << std::exchange(problem, {});
    };
    if (s.contains(QStringLiteral("window/geometry")))
        restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    if (s.contains(QStringLiteral("window/state"))) restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    if (s.contains(QStringLiteral("plots/window"))) {
        toolBar_->setWindowSeconds(
            io::SessionSettings::numberValue(s, QStringLiteral("plots/window"), plots_->window(), &problem));
        note();
    }
    actions_->overlay->setChecked(io::SessionSettings::boolValue(s, QStringLiteral("plots/overlay"), false, &problem));
    note();
    actions_->presentation->setChecked(
        io::SessionSettings::boolValue(s, QStringLiteral("plots/presentation"), false, &problem));
    note();
    if (s.contains(QStringLiteral("plots/rate"))) {
        const double rate = io::SessionSettings::numberValue(s, QStringLiteral("plots/rate"), 1.0, &problem);
        note();
        setRate(rate);
    }
    problems << document_->startSession(
        s, restoreScenario, prompts_,
        offerWithoutBlocking ? LabDocument::RestoreOffer::Offer : LabDocument::RestoreOffer::Ask);
    if (!problems.isEmpty()) statusBar()->showMessage(problems.join(QStringLiteral("; ")), 15000);
}

void LabWindow::closeEvent(QCloseEvent* event)
{
    if (!document_->maybeSave(prompts_)) {
        event->ignore();
        return;
    }
    if (document_->sessionStarted()) {
        const auto settings = io::SessionSettings::open();
        QSettings& s = *settings;
        // The layout before presentation mode, which the next start enters again by itself.
        s.setValue(QStringLiteral("window/geometry"), presentation_->normalGeometry());
        s.setValue(QStringLiteral("window/state"), presentation_->normalState());
        s.setValue(QStringLiteral("plots/window"), plots_->window());
        s.setValue(QStringLiteral("plots/overlay"), actions_->overlay->isChecked());
        s.setValue(QStringLiteral("plots/presentation"), actions_->presentation->isChecked());
        s.setValue(QStringLiteral("plots/rate"), toolBar_->rate());
        if (const QString why = document_->endSession(s); !why.isEmpty())
            // The autosave stays: the next start still offers the edits back.
            prompts_.warn(tr("Save the session"),
                          tr("The session (window layout, plot options, the scenario) was NOT saved.\n\n%1").arg(why));
    }
    frame_->stop();
    bridge_->pause();
    if (help_) help_->close();
    event->accept();
}

}  // namespace hsmc::ui
