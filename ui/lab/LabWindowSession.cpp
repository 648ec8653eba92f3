// SPDX-License-Identifier: MIT
// LabWindow's session: what it restores at start (window layout, plot options, the scenario, an
// autosave offered back) and saves when it closes, through io::SessionSettings.
#include "LabWindow.h"

#include "LabActions.h"
#include "LabDocument.h"
#include "LabToolBar.h"
#include "PlotPanel.h"
#include "PresentationMode.h"
#include "bridge/SimulationBridge.h"
#include "io/SessionSettings.h"
#include "widgets/HelpBrowser.h"

#include <QCloseEvent>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include <utility>

namespace hsmc::ui {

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
