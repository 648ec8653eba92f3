// SPDX-License-Identifier: MIT
#include "FuzzyFileActions.h"

#include "FuzzyEditor.h"
#include "io/FuzzyGainFiles.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>

namespace hsmc::ui {

namespace {
const char* kFisFilter = "MATLAB fuzzy system (*.fis)";
const char* kFllFilter = "fuzzylite (*.fll)";

QString filters()
{
    return QObject::tr(kFisFilter) + QStringLiteral(";;") + QObject::tr(kFllFilter);
}
}  // namespace

FuzzyFileActions::FuzzyFileActions(FuzzyEditor* editor) : QWidget(editor), editor_(editor)
{
    export_ = new QPushButton(tr("Export…"), this);
    export_->setObjectName(QStringLiteral("fuzzyExport"));
    export_->setToolTip(
        tr("Save these sets, centres, k₁ and S_scale as a MATLAB .fis or a fuzzylite .fll file "
           "(a Sugeno system that evaluates to the same η(Sₙ); Help ▸ Method, section 6)"));
    import_ = new QPushButton(tr("Import…"), this);
    import_->setObjectName(QStringLiteral("fuzzyImport"));
    import_->setToolTip(
        tr("Load a .fis or .fll file with the lab's structure: seven ordered triangular sets with "
           "shoulders, constant outputs, weighted average, the rules \"if Sₙ is X then η is X\""));
    note_ = new QLabel(this);
    note_->setWordWrap(true);
    note_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(note_, 1);
    row->addWidget(export_);
    row->addWidget(import_);
    connect(export_, &QPushButton::clicked, this, &FuzzyFileActions::exportWithDialog);
    connect(import_, &QPushButton::clicked, this, &FuzzyFileActions::importWithDialog);

    prompts_.file = [this](const QString& title, const QString& filter, bool save, const QString& suggestion) {
        if (!save) return QFileDialog::getOpenFileName(this, title, suggestion, filter);
        QString chosen = suggestion.endsWith(QStringLiteral(".fll")) ? tr(kFllFilter) : tr(kFisFilter);
        QString path = QFileDialog::getSaveFileName(this, title, suggestion, filter, &chosen);
        // A name typed without a suffix takes the chosen filter's.
        if (!path.isEmpty() && !io::FuzzyGainFiles::formatOf(path))
            path += chosen == tr(kFllFilter) ? QStringLiteral(".fll") : QStringLiteral(".fis");
        return path;
    };
    prompts_.warn = [this](const QString& title, const QString& text) { QMessageBox::warning(this, title, text); };
}

QString FuzzyFileActions::note() const
{
    return note_->text();
}

void FuzzyFileActions::setNote(const QString& text)
{
    note_->setText(text);
}

void FuzzyFileActions::warn(const QString& title, const QString& text)
{
    setNote({});
    if (prompts_.warn) prompts_.warn(title, text);
}

QString FuzzyFileActions::suggestion(const QString& name) const
{
    return QDir(lastFolder_.isEmpty() ? QDir::homePath() : lastFolder_).filePath(name);
}

bool FuzzyFileActions::exportTo(const QString& path)
{
    const auto format = io::FuzzyGainFiles::formatOf(path);
    if (!format) {
        warn(tr("Export the fuzzy gain"),
             tr("%1: name the file .fis (MATLAB) or .fll (fuzzylite).").arg(QDir::toNativeSeparators(path)));
        return false;
    }
    QString error;
    if (!io::FuzzyGainFiles::save(path, editor_->params(), editor_->sScale(), *format, &error)) {
        warn(tr("Export the fuzzy gain"), error);
        return false;
    }
    lastFolder_ = QFileInfo(path).absolutePath();
    setNote(tr("Exported to %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool FuzzyFileActions::importFrom(const QString& path)
{
    QString error;
    const auto got = io::FuzzyGainFiles::load(path, &error);
    if (!got.ok()) {
        warn(tr("Import a fuzzy gain"), tr("Not imported — %1").arg(error));
        return false;
    }
    lastFolder_ = QFileInfo(path).absolutePath();
    const double before = editor_->sScale();
    if (editor_->importParams(got.fuzzy, got.sScale)) {
        setNote(tr("Imported %1").arg(QFileInfo(path).fileName()));
    } else {
        // The sets arrived; the window does not take S_scale from the editor. Say so, never hide it.
        setNote(tr("Imported %1, but not its S_scale = %2: set S_scale on the parameter panel "
                   "(it stays %3 here)")
                    .arg(QFileInfo(path).fileName())
                    .arg(got.sScale, 0, 'g', 17)
                    .arg(before, 0, 'g', 17));
    }
    return true;
}

void FuzzyFileActions::exportWithDialog()
{
    if (!prompts_.file) return;
    const QString path = prompts_.file(tr("Export the fuzzy gain"), filters(), true, suggestion("hrfsmc-gain.fis"));
    if (!path.isEmpty()) exportTo(path);
}

void FuzzyFileActions::importWithDialog()
{
    if (!prompts_.file) return;
    const QString path = prompts_.file(tr("Import a fuzzy gain"),
                                       tr("Fuzzy systems (*.fis *.fll);;") + filters() + tr(";;All files (*)"), false,
                                       suggestion(QString()));
    if (!path.isEmpty()) importFrom(path);
}

}  // namespace hsmc::ui
