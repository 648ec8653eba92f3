// SPDX-License-Identifier: MIT
#include "PaperReproduction.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QUrl>

#include <algorithm>

namespace hsmc::ui {

namespace {
QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}

// hsmc-cli's progress line "[  3/ 40] what" (ui/report's ProgressCallback, one per step): done,
// total and what. Anything else is not progress. Only the bar reads it; the outcome never does.
bool parseProgress(const QString& line, int& done, int& total, QString& what)
{
    const QString l = line.trimmed();
    const qsizetype close = l.indexOf(QLatin1Char(']'));
    if (!l.startsWith(QLatin1Char('[')) || close < 0) return false;
    const QStringList parts = l.mid(1, close - 1).split(QLatin1Char('/'));
    if (parts.size() != 2) return false;
    bool okDone = false, okTotal = false;
    done = parts[0].trimmed().toInt(&okDone);
    total = parts[1].trimmed().toInt(&okTotal);
    what = l.mid(close + 1).trimmed();
    return okDone && okTotal && total > 0;
}
}  // namespace

PaperReproduction::PaperReproduction(const LabPrompts& prompts, QWidget* dialogParent)
    : QObject(dialogParent), prompts_(prompts), dialogParent_(dialogParent)
{
}

QString PaperReproduction::program() const
{
    if (!program_.isEmpty()) return program_;
    QString cli = QStandardPaths::findExecutable(QStringLiteral("hsmc-cli"), {QCoreApplication::applicationDirPath()});
    if (cli.isEmpty()) cli = QStandardPaths::findExecutable(QStringLiteral("hsmc-cli"));
    return cli;
}

void PaperReproduction::start()
{
    if (process_) {
        if (progress_) progress_->raise();
        return;
    }
    const QString cli = program();
    if (cli.isEmpty()) {
        prompts_.warn(tr("Reproduce the paper"),
                      tr("hsmc-cli was not found next to hsmc-lab (%1) nor on the PATH: it runs the reproduction.")
                          .arg(native(QCoreApplication::applicationDirPath())));
        return;
    }
    const QString dir = prompts_.directory(tr("Reproduce the paper's figures — choose an output folder"));
    if (dir.isEmpty()) return;
    const auto full =
        prompts_.ask(tr("Reproduce the paper"),
                     tr("Run the paper's cases for their full durations?\n\nYes: as in the paper (a minute or more).\n"
                        "No: a quick look at 0.2 × the durations (its verdicts do not judge the paper)."),
                     QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, QMessageBox::Yes);
    if (full == QMessageBox::Cancel) return;

    outDir_ = dir;
    log_.clear();
    cancelled_ = false;
    auto* proc = new QProcess(this);
    process_ = proc;
    auto* dlg = new QProgressDialog(tr("Starting…"), tr("Cancel"), 0, 0, dialogParent_);
    dlg->setObjectName(QStringLiteral("reproduceProgress"));
    dlg->setWindowTitle(tr("Reproducing the paper"));
    dlg->setWindowModality(Qt::NonModal);  // the lab keeps working meanwhile
    dlg->setAutoClose(false);
    dlg->setAutoReset(false);
    dlg->setMinimumDuration(0);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    dlg->setMinimumWidth(460);
    progress_ = dlg;
    // canceled() is also emitted when the dialog closes; only a press while the run is on counts.
    connect(dlg, &QProgressDialog::canceled, this, [this] {
        if (!process_ || process_->state() == QProcess::NotRunning) return;
        cancelled_ = true;
        process_->kill();
    });
    connect(proc, &QProcess::readyReadStandardError, this, &PaperReproduction::readProgress);
    connect(proc, &QProcess::finished, this,
            [this](int code, QProcess::ExitStatus st) { onFinished(code, st == QProcess::CrashExit); });
    connect(proc, &QProcess::errorOccurred, this, [this, proc, cli](QProcess::ProcessError e) {
        if (e != QProcess::FailedToStart) return;
        const QString why = proc->errorString();
        if (progress_) {
            progress_->disconnect(this);
            progress_->close();
        }
        proc->deleteLater();
        process_.clear();
        emit finished(Outcome::Failed, outDir_);
        prompts_.warn(tr("Reproduce the paper"), tr("%1 did not start: %2").arg(native(cli), why));
    });
    QStringList args{QStringLiteral("reproduce"), QStringLiteral("--out"), dir};
    if (full == QMessageBox::No) args << QStringLiteral("--short");
    proc->start(cli, args);
    dlg->show();
}

void PaperReproduction::readProgress()
{
    if (!process_) return;
    const QString text = QString::fromUtf8(process_->readAllStandardError());
    log_ += text;
    if (!progress_) return;
    for (const QString& line : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        int done = 0, total = 0;
        QString what;
        if (!parseProgress(line, done, total, what)) continue;
        progress_->setMaximum(total);
        progress_->setValue(std::min(done, total));
        progress_->setLabelText(what);
    }
}

void PaperReproduction::onFinished(int exitCode, bool crashed)
{
    readProgress();
    if (progress_) {
        progress_->disconnect(this);  // closing emits canceled(): not the user's
        progress_->close();
    }
    if (process_) process_->deleteLater();
    process_.clear();
    const QString dir = native(outDir_);
    if (cancelled_) {
        emit finished(Outcome::Cancelled, outDir_);
        emit message(tr("The reproduction was cancelled; %1 holds what was written.").arg(dir), 8000);
        return;
    }
    const QDir out(outDir_);
    const bool reportWritten = QFile::exists(out.filePath(QStringLiteral("report.md")));
    if (crashed || exitCode != 0 || !reportWritten) {
        const QString why = crashed         ? tr("it crashed")
                            : exitCode != 0 ? tr("exit code %1").arg(exitCode)
                                            : tr("no report.md was written in %1").arg(dir);
        const QStringList lines = log_.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        emit finished(Outcome::Failed, outDir_);
        prompts_.warn(tr("Reproduce the paper"),
                      tr("The reproduction failed (%1).\n\n%2")
                          .arg(why)
                          .arg(lines.mid(std::max<qsizetype>(0, lines.size() - 6)).join('\n')));
        return;
    }
    emit finished(Outcome::Succeeded, outDir_);
    const QString html = out.filePath(QStringLiteral("report.html"));
    const QString report = QFile::exists(html) ? html : out.filePath(QStringLiteral("report.md"));
    const auto b = prompts_.ask(tr("Reproduce the paper"),
                                tr("Done: figures, traces and the report are in %1.\n\nOpen the report?").arg(dir),
                                QMessageBox::Open | QMessageBox::Close, QMessageBox::Open);
    if (b == QMessageBox::Open) prompts_.openUrl(QUrl::fromLocalFile(report));
}

}  // namespace hsmc::ui
