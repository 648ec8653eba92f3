// SPDX-License-Identifier: MIT
#pragma once
// LabPrompts: the lab's dialogs as replaceable functions. Every class of the lab that asks the
// user something goes through one of these, so a test (or a headless run) can answer it.
// defaults() gives the real dialogs, parented to a window. GUI thread only.
#include "ImageExportOptions.h"

#include <QMessageBox>
#include <QString>

#include <functional>

class QUrl;
class QWidget;

namespace hsmc::ui {

struct LabPrompts {
    /// A file to open (save = false) or write; empty when cancelled. suggestion: a path or name.
    std::function<QString(const QString& title, const QString& filter, bool save, const QString& suggestion)> file;
    /// A folder (for the paper reproduction); empty when cancelled.
    std::function<QString(const QString& title)> directory;
    /// A question; returns the button pressed.
    std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                              QMessageBox::StandardButtons buttons,
                                              QMessageBox::StandardButton defaultButton)>
        ask;
    /// A failure the user must see.
    std::function<void(const QString& title, const QString& text)> warn;
    /// A notice that needs no answer (e.g. the reproduction was cancelled).
    std::function<void(const QString& title, const QString& text)> inform;
    /// The image export size and resolution; false when cancelled.
    std::function<bool(ImageExportOptions& options, const QString& what)> imageOptions;
    /// Opens a file or folder in the desktop's viewer.
    std::function<void(const QUrl& url)> openUrl;

    /// The real dialogs (QFileDialog, QMessageBox, ImageExportDialog, QDesktopServices) over parent.
    [[nodiscard]] static LabPrompts defaults(QWidget* parent);
};

}  // namespace hsmc::ui
