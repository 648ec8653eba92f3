// SPDX-License-Identifier: MIT
#pragma once
// PaperReproduction: Simulation ▸ Reproduce the paper's figures. start() asks for an output
// folder and the durations (full or 0.2×), runs `hsmc-cli reproduce --out DIR [--short]` in the
// background with a non-modal progress dialog (the lab keeps working meanwhile), and says what
// happened when it ends:
// - success — exit code 0 and report.md written: "Done … Open the report?";
// - cancelled — only when the user pressed Cancel: a status line, the folder keeps what was written;
// - anything else (a crash, an exit code, no report): a warning with the last lines the command
//   wrote.
// The outcome never depends on what the command printed; its "[done/total] step" lines only move
// the progress bar. Dialogs go through LabPrompts. GUI thread only.
#include "LabPrompts.h"

#include <QObject>
#include <QPointer>
#include <QString>

class QProcess;
class QProgressDialog;
class QWidget;

namespace hsmc::ui {

class PaperReproduction : public QObject {
    Q_OBJECT
public:
    /// prompts must outlive this object; dialogParent parents the progress dialog.
    PaperReproduction(const LabPrompts& prompts, QWidget* dialogParent);

    /// Asks, then starts the reproduction; raises the progress dialog when one is running.
    void start();
    [[nodiscard]] bool running() const { return !process_.isNull(); }

    /// The command to run (default: hsmc-cli next to the executable, else on the PATH).
    void setProgram(const QString& path) { program_ = path; }
    [[nodiscard]] QString program() const;

    enum class Outcome { Succeeded, Cancelled, Failed };

signals:
    /// The run ended (outDir: the chosen folder).
    void finished(hsmc::ui::PaperReproduction::Outcome outcome, const QString& outDir);
    /// A line for the status bar.
    void message(const QString& text, int timeoutMs);

private:
    void onFinished(int exitCode, bool crashed);
    void readProgress();

    const LabPrompts& prompts_;
    QWidget* dialogParent_;
    QString program_;
    QPointer<QProcess> process_;
    QPointer<QProgressDialog> progress_;
    QString outDir_;
    QString log_;
    bool cancelled_ = false;
};

}  // namespace hsmc::ui
