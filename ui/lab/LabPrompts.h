// SPDX-License-Identifier: MIT
#pragma once
// LabPrompts: the lab's dialogs as replaceable functions. Every class of the lab that asks the
// user something goes through one of these, so a test (or a headless run) can answer it.
// defaults() gives the real dialogs, parented to a window. GUI thread only.
#include "ImageExportOptions.h"
#include "report/ReproductionPrompts.h"

#include <QMessageBox>
#include <QString>

#include <functional>

class QUrl;
class QWidget;

namespace hsmc::ui {

/// The questions a reproduction asks (a folder, ask, warn, inform, openUrl) are
/// report::ReproductionPrompts' own: the lab's prompts are those plus its file and image dialogs,
/// so the Reproduce action passes them on as they are.
struct LabPrompts : report::ReproductionPrompts {
    /// A file to open (save = false) or write; empty when cancelled. suggestion: a path or name.
    std::function<QString(const QString& title, const QString& filter, bool save, const QString& suggestion)> file;
    /// The image export size and resolution; false when cancelled.
    std::function<bool(ImageExportOptions& options, const QString& what)> imageOptions;

    /// The real dialogs (QFileDialog, QMessageBox, ImageExportDialog, QDesktopServices) over parent.
    [[nodiscard]] static LabPrompts defaults(QWidget* parent);
};

}  // namespace hsmc::ui
