// SPDX-License-Identifier: MIT
#pragma once
// LabDocument: the lab's document — the scenario being edited, the preset file it came from or
// was saved to, its name and description, whether it has unsaved edits, the session kept in
// QSettings between runs and the autosave of unsaved edits.
//
// It holds no widget and never talks to the simulation: the window tells it the scenario after
// every load and accepted edit (setScenario, loaded), gives it a loader (how a scenario read from
// a file reaches the simulation), and it says what changed (modifiedChanged, titleChanged). Files
// go through ui/io (presets, QSaveFile); questions and failures through LabPrompts. GUI thread only.
//
// The document also holds the plot rows' signals (setPlots; empty: the default rows), saved with
// the preset as its "plots" and given back on every open or restore (plotsLoaded).
//
// Unsaved = the scenario's preset JSON differs from the JSON last loaded or saved. The autosave
// (AppDataLocation/autosave.json) is written every few seconds while there are unsaved edits and
// removed when they are saved or the session ends cleanly; a session that did not end cleanly
// leaves it behind, and the next start offers it back.
#include "LabPrompts.h"

#include "io/Preset.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QObject>
#include <QString>

#include <functional>
#include <string>
#include <vector>

class QSettings;
class QTimer;

namespace hsmc::ui {

class LabDocument : public QObject {
    Q_OBJECT
public:
    explicit LabDocument(QObject* parent = nullptr);

    // ---- the scenario ------------------------------------------------------------------------
    /// The scenario as it is now (after an accepted edit); recomputes the unsaved state.
    void setScenario(const core::Scenario& s);
    /// A scenario replaced the old one (a load, a plant switch): it is the saved state. The file
    /// and the words stay until setSource() says where it came from.
    void loaded(const core::Scenario& s);
    /// Where the current scenario came from: a preset file (empty: none, Save asks) and its words.
    /// The current scenario becomes the saved state.
    void setSource(const QString& path, const QString& name, const QString& description);
    /// The current scenario is saved nowhere (a restored autosave): it counts as unsaved.
    void markUnsaved();
    /// Where the scenario came from as it is now (file, words, what counts as saved), as a
    /// function that puts it back: an undone load returns to the file before it.
    [[nodiscard]] std::function<void()> sourceSnapshot();

    [[nodiscard]] const core::Scenario& scenario() const { return scenario_; }
    /// The plot rows' signal ids (empty: the default rows); a change is an unsaved edit.
    void setPlots(std::vector<std::vector<std::string>> rows);
    [[nodiscard]] const std::vector<std::vector<std::string>>& plots() const { return plots_; }
    [[nodiscard]] bool isModified() const { return modified_; }
    [[nodiscard]] QString file() const { return file_; }
    [[nodiscard]] QString name() const { return name_; }
    [[nodiscard]] QString description() const { return description_; }
    [[nodiscard]] io::PresetInfo info() const { return {name_, description_}; }
    /// For people: the preset's name, else the file's base name, else "<plant>, paper case".
    [[nodiscard]] QString displayName() const;
    /// The controller parameters that differ from the paper's case, for a figure's caption:
    /// "Differs from the paper's case: HRSMC k = 3.88 (paper 3); both k1 = 5 (paper 0.01)", or
    /// "The paper's gains." when none does; then, when the plant is not its model, " True plant:
    /// m1 +10 %; friction at cart; …" (core::describe).
    [[nodiscard]] QString changesFromPaper() const;
    /// The window title: "<displayName>[*] — HSMC Lab" ([*] is Qt's unsaved-edits marker).
    [[nodiscard]] QString title() const;

    // ---- opening -----------------------------------------------------------------------------
    /// Loads a scenario into the lab (the window's loadScenario): false with *error when refused.
    using Loader = std::function<bool(const core::Scenario& s, QString* error)>;
    void setLoader(Loader loader) { loader_ = std::move(loader); }
    /// Opens a preset file (a path or a ":/presets/…" resource; a resource is not a file Save
    /// writes to). On failure warns, naming the field, and nothing changes.
    bool openFile(const QString& path, const LabPrompts& prompts);
    /// File ▸ Open: asks to save unsaved edits, then for the file.
    void openDialog(const LabPrompts& prompts);
    /// File ▸ Open preset from CSV: the preset in a trace CSV's comments (not a file to save to).
    void openFromCsvDialog(const LabPrompts& prompts);
    /// A plant's default scenario: the first built-in preset that declares this plant id (its
    /// paper case with the preset's words), else the paper case itself. Throws
    /// std::invalid_argument for an unknown plant.
    [[nodiscard]] static core::Scenario defaultScenario(const QString& plantId);

    // ---- saving ------------------------------------------------------------------------------
    /// Writes the scenario as a preset to path (QSaveFile). A path other than the current file is
    /// a new preset: its name is the file's and its description says where it started from. On
    /// success the document is saved (not modified) and the autosave is removed; on failure false
    /// with *error and nothing changes.
    bool writeTo(const QString& path, QString* error = nullptr);
    /// writeTo, with a failure shown to the user.
    bool saveAs(const QString& path, const LabPrompts& prompts);
    /// Save: to the current file, or to one the user chooses; failures are shown. False when
    /// cancelled or failed.
    bool save(const LabPrompts& prompts);
    /// File ▸ Save as: asks for the file (".json" added when it has no suffix).
    bool saveAsDialog(const LabPrompts& prompts);
    /// Asks to save unsaved edits before they would be lost: false when the user cancelled.
    bool maybeSave(const LabPrompts& prompts);
    /// "HSMC Lab presets (*.json);;All files (*)".
    [[nodiscard]] static QString presetFilter();

    // ---- session and autosave ----------------------------------------------------------------
    /// Starts the session: loads the scenario the last session left in settings (when
    /// restoreScenario) with its file, words and saved state; if that session did not end cleanly
    /// and left an autosave, offers it back (restored edits count as unsaved); then marks the
    /// session unclean until endSession() and starts the autosave.
    /// Returns what it could not read or write, for the status bar (empty: nothing).
    /// How an autosave left by a session that did not end cleanly is offered back: a question
    /// (Ask), or without blocking (Offer: autosaveOffered() is emitted, and restoreAutosave() or
    /// discardAutosave() answers it later; unanswered, the next start offers it again).
    enum class RestoreOffer { Ask, Offer };
    [[nodiscard]] QStringList startSession(QSettings& settings, bool restoreScenario, const LabPrompts& prompts,
                                           RestoreOffer offer = RestoreOffer::Ask);
    /// An autosave offered back and not answered yet.
    [[nodiscard]] bool hasAutosaveOffer() const { return !offeredPath_.isEmpty(); }
    /// Loads the offered autosave with its preset's name and file (Save writes to that file); its
    /// edits count as unsaved. A failure is shown and the autosave is kept. False when nothing
    /// was restored.
    bool restoreAutosave(const LabPrompts& prompts);
    /// Deletes the offered autosave.
    void discardAutosave();
    /// Writes the document's part of the session (after "Discard", what was saved rather than the
    /// discarded edits), marks it clean, removes the autosave and stops it. No-op before
    /// startSession().
    /// Returns why the session was not saved (the autosave is then kept), or empty.
    [[nodiscard]] QString endSession(QSettings& settings);
    [[nodiscard]] bool sessionStarted() const { return sessionStarted_; }

    /// AppDataLocation/autosave.json.
    [[nodiscard]] static QString autosavePath();
    /// AppDataLocation/autosave-offered.json: an autosave offered back and not answered yet (kept
    /// apart, so this session's own autosave does not overwrite it).
    [[nodiscard]] static QString offeredAutosavePath();
    void setAutosaveInterval(int ms);
    /// Writes the autosave now if there are unsaved edits not written yet; false (with
    /// autosaveFailed) when the write failed.
    bool autosave();

signals:
    void modifiedChanged(bool modified);
    void titleChanged(const QString& title);
    /// A line for the status bar ("Saved …").
    void message(const QString& text, int timeoutMs);
    void autosaveFailed(const QString& error);
    /// An autosave is offered back without blocking (RestoreOffer::Offer): when it was written
    /// and what it holds (its preset's name).
    void autosaveOffered(const QString& when, const QString& what);
    /// A file or a restored session chose the plot rows (empty: the default rows).
    void plotsLoaded(const std::vector<std::vector<std::string>>& rows);

private:
    void update();
    /// The preset JSON of the scenario and the plot rows (what "unsaved" compares).
    [[nodiscard]] QByteArray toJson(const core::Scenario& s) const;
    /// Rows read with a scenario: they become the document's and the plots'.
    void takePlots(const std::vector<std::vector<std::string>>& rows);
    /// <autosave>.source: the preset file an autosave's edits started from, one line.
    [[nodiscard]] static QString sourcePath(const QString& autosave);
    [[nodiscard]] static QString readSource(const QString& autosave);
    static void removeAutosave(const QString& autosave);
    bool load(const core::Scenario& s, QString* error);

    Loader loader_;
    core::Scenario scenario_;
    std::vector<std::vector<std::string>> plots_;
    core::EventLog events_;  // a loaded preset's events: the lab does not play them, saving keeps them
    QByteArray json_;        // presetToJson(scenario_)
    QByteArray savedJson_;   // the JSON last loaded or saved; empty: saved nowhere
    QByteArray autosavedJson_;
    QString autosavedFile_;  // the preset file recorded beside the autosave (<autosave>.source)
    QString offeredPath_;    // the autosave offered back and not answered yet; empty: none
    QString offeredFile_;    // the preset file that autosave's edits started from
    QString plantName_;      // the plant's name for people, for the title
    QString file_;           // the preset file Save writes to; empty: none yet
    QString name_;           // the preset's name, for the title
    QString description_;
    bool modified_ = false;
    QString title_;
    bool sessionStarted_ = false;
    QTimer* autosaveTimer_ = nullptr;
};

}  // namespace hsmc::ui
