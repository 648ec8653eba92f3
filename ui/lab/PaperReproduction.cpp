// SPDX-License-Identifier: MIT
#include "PaperReproduction.h"

#include "report/ReproductionDialog.h"

#include <QDir>
#include <QPointer>
#include <QStatusBar>

namespace hsmc::ui {

void startPaperReproduction(QWidget* window, const LabPrompts& prompts, QStatusBar* status)
{
    report::ReproductionPrompts p;
    p.directory = prompts.directory;
    p.ask = prompts.ask;
    p.warn = prompts.warn;
    p.inform = prompts.inform;
    p.openUrl = prompts.openUrl;
    auto* d = report::ReproductionDialog::start(window, p);
    if (!d || !status) return;
    QPointer<QStatusBar> bar = status;
    QObject::connect(d, &report::ReproductionDialog::finished, status, [bar](const report::ReproductionResult& r) {
        if (!bar) return;
        bar->showMessage(
            r.succeeded() ? QObject::tr("The paper's reproduction is done: %1").arg(QDir::toNativeSeparators(r.outDir))
                          : QObject::tr("The paper's reproduction did not finish: %1").arg(r.message),
            10000);
    });
}

}  // namespace hsmc::ui
