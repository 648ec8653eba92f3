// SPDX-License-Identifier: MIT
#pragma once
// The lab's "Reproduce the paper's figures…": asks for a folder and for full or shortened runs,
// runs a ReproductionRunner in-process behind a progress dialog with a Cancel button (the lab
// keeps working meanwhile), and at the end says what happened — "Done — open the report?" on
// success, that it was cancelled only when it was, the error otherwise.
//
// Every question goes through ReproductionPrompts, so a test can answer them; a prompt left
// empty uses the standard dialog. The signatures match the lab window's prompts.
//
// GUI thread only.
#include "ReproduceOptions.h"
#include "ReproductionResult.h"
#include "ReproductionRunner.h"

#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <QString>
#include <QUrl>

#include <functional>

class QWidget;

namespace hsmc::report {

struct ReproductionPrompts {
    /// A folder for the output; empty when cancelled.
    std::function<QString(const QString& title)> directory;
    /// A question; returns the button pressed.
    std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                              QMessageBox::StandardButtons buttons,
                                              QMessageBox::StandardButton defaultButton)>
        ask;
    /// A failure the user must see.
    std::function<void(const QString& title, const QString& text)> warn;
    /// A notice (the run was cancelled).
    std::function<void(const QString& title, const QString& text)> inform;
    /// Opens a file in the desktop's viewer.
    std::function<void(const QUrl& url)> openUrl;
};

class ReproductionDialog : public QObject {
    Q_OBJECT
public:
    /// The one call the lab makes. Asks for the folder and the durations, then runs; returns the
    /// dialog (owned by parent, deleted after it has said how it ended), or nullptr when the user
    /// cancelled a question. While one runs for this parent, raises it and returns it instead.
    /// base: the figure size, SVG, threads and a duration scale for the full run (tests shorten it);
    /// its outDir is ignored (the folder is asked for).
    static ReproductionDialog* start(QWidget* parent, const ReproductionPrompts& prompts = {},
                                     const ReproduceOptions& base = {});

    /// The progress dialog (object name "reproduceProgress"), for tests and for raising it.
    [[nodiscard]] QProgressDialog* progressDialog() const { return progress_; }
    [[nodiscard]] ReproductionRunner& runner() { return runner_; }

    static constexpr const char* kTitle = "Reproduce the paper";

signals:
    /// After the ending has been said (the last prompt answered).
    void finished(const hsmc::report::ReproductionResult& result);

private:
    ReproductionDialog(QWidget* parent, const ReproductionPrompts& prompts);
    void run(const ReproduceOptions& options);
    void requestCancel();
    void onProgress(int done, int total, const QString& what);
    void onFinished(const ReproductionResult& result);

    QWidget* window_;
    ReproductionPrompts prompts_;
    ReproductionRunner runner_;
    QPointer<QProgressDialog> progress_;
};

}  // namespace hsmc::report
