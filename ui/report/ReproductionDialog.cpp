// SPDX-License-Identifier: MIT
#include "ReproductionDialog.h"

#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QProgressDialog>
#include <QWidget>

namespace hsmc::report {

namespace {

QString title()
{
    return QObject::tr(ReproductionDialog::kTitle);
}

// The standard dialogs, for the prompts a caller left empty.
ReproductionPrompts withDefaults(QWidget* parent, ReproductionPrompts p)
{
    if (!p.directory)
        p.directory = [parent](const QString& t) {
            return QFileDialog::getExistingDirectory(parent, t, QDir::homePath());
        };
    if (!p.ask)
        p.ask = [parent](const QString& t, const QString& text, QMessageBox::StandardButtons buttons,
                         QMessageBox::StandardButton def) {
            return QMessageBox::question(parent, t, text, buttons, def);
        };
    if (!p.warn) p.warn = [parent](const QString& t, const QString& text) { QMessageBox::warning(parent, t, text); };
    if (!p.inform)
        p.inform = [parent](const QString& t, const QString& text) { QMessageBox::information(parent, t, text); };
    if (!p.openUrl) p.openUrl = [](const QUrl& url) { QDesktopServices::openUrl(url); };
    return p;
}

}  // namespace

ReproductionDialog::ReproductionDialog(QWidget* parent, const ReproductionPrompts& prompts)
    : QObject(parent), window_(parent), prompts_(withDefaults(parent, prompts))
{
    setObjectName(QStringLiteral("reproductionDialog"));
    connect(&runner_, &ReproductionRunner::progress, this, &ReproductionDialog::onProgress);
    connect(&runner_, &ReproductionRunner::finished, this, &ReproductionDialog::onFinished);
}

ReproductionDialog* ReproductionDialog::start(QWidget* parent, const ReproductionPrompts& prompts,
                                              const ReproduceOptions& base)
{
    if (parent) {
        for (auto* running : parent->findChildren<ReproductionDialog*>(QString(), Qt::FindDirectChildrenOnly))
            if (running->runner_.isRunning()) {
                if (running->progress_) {
                    running->progress_->raise();
                    running->progress_->activateWindow();
                }
                return running;
            }
    }
    const ReproductionPrompts p = withDefaults(parent, prompts);
    const QString dir = p.directory(tr("Reproduce the paper's figures — choose an output folder"));
    if (dir.isEmpty()) return nullptr;
    const auto full =
        p.ask(title(),
              tr("Run the paper's cases for their full durations?\n\nYes: as in the paper (a minute or more).\n"
                 "No: a quick look at %1 × the durations (its verdicts do not judge the paper).")
                  .arg(kShortDurationScale),
              QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, QMessageBox::Yes);
    if (full != QMessageBox::Yes && full != QMessageBox::No) return nullptr;

    ReproduceOptions options = base;
    options.outDir = dir;
    if (full == QMessageBox::No) options.durationScale *= kShortDurationScale;
    options.command = QString("hsmc-cli reproduce --out \"%1\"").arg(QDir::toNativeSeparators(dir));
    if (options.durationScale != 1.0) options.command += " --duration-scale " + QString::number(options.durationScale);

    auto* d = new ReproductionDialog(parent, p);
    d->run(options);
    return d;
}

void ReproductionDialog::run(const ReproduceOptions& options)
{
    auto* dlg = new QProgressDialog(tr("Starting…"), tr("Cancel"), 0, 0, window_);
    dlg->setObjectName(QStringLiteral("reproduceProgress"));
    dlg->setWindowTitle(tr("Reproducing the paper"));
    dlg->setWindowModality(Qt::NonModal);  // the lab keeps working meanwhile
    dlg->setAutoClose(false);
    dlg->setAutoReset(false);
    dlg->setMinimumDuration(0);
    dlg->setMinimumWidth(460);
    progress_ = dlg;
    // Cancel (the button, Escape or closing the dialog) asks the runner to stop; the dialog stays
    // until the runner says it has, so "cancelled" is only said when the run really ended so.
    // QProgressDialog emits canceled() for all three.
    connect(dlg, &QProgressDialog::canceled, this, &ReproductionDialog::requestCancel);
    runner_.start(options);
    dlg->show();
}

void ReproductionDialog::requestCancel()
{
    if (!runner_.isRunning()) return;
    runner_.cancel();
    if (progress_) {
        progress_->show();
        progress_->setLabelText(tr("Cancelling…"));
    }
}

void ReproductionDialog::onProgress(int done, int total, const QString& what)
{
    if (!progress_) return;
    progress_->setMaximum(total);
    progress_->setValue(done);
    progress_->setLabelText(what);
}

void ReproductionDialog::onFinished(const ReproductionResult& result)
{
    if (progress_) {
        // Closing a QProgressDialog emits canceled(): disconnect first, so the ending is not
        // mistaken for a cancel (the defect the subprocess version had).
        disconnect(progress_, nullptr, this, nullptr);
        progress_->close();
        progress_->deleteLater();
    }
    switch (result.status) {
        case ReproductionResult::Status::Succeeded: {
            QString text = tr("Done — open the report?\n\nThe figures, the traces and the report are in %1.")
                               .arg(QDir::toNativeSeparators(result.outDir));
            if (!result.warnings.isEmpty()) text += "\n\n" + tr("Warnings:") + "\n" + result.warnings.join('\n');
            const auto b = prompts_.ask(title(), text, QMessageBox::Open | QMessageBox::Close, QMessageBox::Open);
            if (b == QMessageBox::Open) prompts_.openUrl(QUrl::fromLocalFile(result.htmlReportPath));
            break;
        }
        case ReproductionResult::Status::Cancelled:
            prompts_.inform(title(), result.message);
            break;
        case ReproductionResult::Status::Failed:
            prompts_.warn(title(), tr("The reproduction failed: %1").arg(result.message));
            break;
    }
    emit finished(result);
    deleteLater();
}

}  // namespace hsmc::report
