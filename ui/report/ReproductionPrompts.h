// SPDX-License-Identifier: MIT
#pragma once
// The questions the paper's reproduction asks, as replaceable functions (ReproductionDialog); a
// prompt left empty uses the standard dialog. The lab's LabPrompts extend these.
#include <QMessageBox>
#include <QString>
#include <QUrl>

#include <functional>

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

}  // namespace hsmc::report
