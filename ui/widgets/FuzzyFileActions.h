// SPDX-License-Identifier: MIT
#pragma once
// FuzzyFileActions: the fuzzy editor's "Export…" and "Import…" buttons — HRFSMC's fuzzy gain as a
// MATLAB .fis or a fuzzylite .fll file (how it is written: core/io/FuzzyGainExchange.h).
// - Export writes the editor's sets, centres, k1 and S_scale through QSaveFile (ui/io/
//   FuzzyGainFiles); the format is the file name's suffix (the dialog adds the chosen filter's).
// - Import reads a file with the lab's structure and hands it to FuzzyEditor::importParams, which
//   emits the edit signals a drag does; a file with another structure is refused with a warning
//   naming the line and what differs, and the editor keeps what it had.
// The dialogs are replaceable functions (tests; a window that wants its own). GUI thread only.
#include <QString>
#include <QWidget>

#include <functional>

class QLabel;
class QPushButton;

namespace hsmc::ui {

class FuzzyEditor;

class FuzzyFileActions : public QWidget {
    Q_OBJECT
public:
    struct Prompts {
        /// A file to open (save = false) or write; empty when cancelled. suggestion: a path.
        std::function<QString(const QString& title, const QString& filter, bool save, const QString& suggestion)> file;
        /// A failure the user must see.
        std::function<void(const QString& title, const QString& text)> warn;
    };

    explicit FuzzyFileActions(FuzzyEditor* editor);

    [[nodiscard]] Prompts& prompts() { return prompts_; }
    /// Writes the editor's gain to path (.fis or .fll); false, with a warning, on failure.
    bool exportTo(const QString& path);
    /// Loads path into the editor; false, with a warning, when it is refused.
    bool importFrom(const QString& path);
    /// Asks for a file and exports / imports it (the buttons' actions).
    void exportWithDialog();
    void importWithDialog();

    [[nodiscard]] QPushButton* exportButton() const { return export_; }
    [[nodiscard]] QPushButton* importButton() const { return import_; }
    /// The note beside the buttons: what the last export or import did.
    [[nodiscard]] QString note() const;

private:
    void setNote(const QString& text);
    void warn(const QString& title, const QString& text);
    [[nodiscard]] QString suggestion(const QString& name) const;

    FuzzyEditor* editor_;
    Prompts prompts_;
    QString lastFolder_;
    QPushButton* export_ = nullptr;
    QPushButton* import_ = nullptr;
    QLabel* note_ = nullptr;
};

}  // namespace hsmc::ui
