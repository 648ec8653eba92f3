// SPDX-License-Identifier: MIT
#include "LabPrompts.h"

#include "ImageExportDialog.h"

#include <QDesktopServices>
#include <QFileDialog>
#include <QUrl>

namespace hsmc::ui {

LabPrompts LabPrompts::defaults(QWidget* parent)
{
    LabPrompts p;
    p.file = [parent](const QString& title, const QString& filter, bool save, const QString& suggestion) {
        return save ? QFileDialog::getSaveFileName(parent, title, suggestion, filter)
                    : QFileDialog::getOpenFileName(parent, title, suggestion, filter);
    };
    p.directory = [parent](const QString& title) { return QFileDialog::getExistingDirectory(parent, title); };
    p.ask = [parent](const QString& title, const QString& text, QMessageBox::StandardButtons buttons,
                     QMessageBox::StandardButton def) {
        return QMessageBox::question(parent, title, text, buttons, def);
    };
    p.warn = [parent](const QString& title, const QString& text) { QMessageBox::warning(parent, title, text); };
    p.inform = [parent](const QString& title, const QString& text) { QMessageBox::information(parent, title, text); };
    p.imageOptions = [parent](ImageExportOptions& o, const QString& what) {
        ImageExportDialog d(o, what, parent);
        if (d.exec() != QDialog::Accepted) return false;
        o = d.options();
        return true;
    };
    p.openUrl = [](const QUrl& url) { QDesktopServices::openUrl(url); };
    return p;
}

}  // namespace hsmc::ui
