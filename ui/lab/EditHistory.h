// SPDX-License-Identifier: MIT
#pragma once
// EditHistory: undo and redo of every edit of the lab (QUndoStack). An edit the router accepted
// (EditRouter::changed) becomes a TuningCommand — the successive values of one slider drag (or
// one drag in the fuzzy editor) merge into one, closed at the release — and a load that replaced
// the scenario (a plant switch, a preset) a LoadCommand. Undo goes back through the same routes:
// the router for parameters (applied from the current time on, marked like any edit, the trace
// is not rewound), the window's loader for a load. "Revert to preset" is one more undoable edit:
// the parameters of the scenario last loaded.
//
// The actions (Undo "Ctrl+Z", Redo "Ctrl+Shift+Z", Revert to preset) are added to the host so
// their shortcuts work with the menus closed; addToMenus() puts them in an Edit menu and File.
// GUI thread only.
#include "EditRouter.h"

#include "LoadCommand.h"
#include "sim/Scenario.h"

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenuBar;
class QUndoStack;
class QWidget;

namespace hsmc::ui {

class EditHistory : public QObject {
    Q_OBJECT
public:
    using Loader = std::function<bool(const core::Scenario& s, QString* error)>;
    /// Whether the user still holds the control of an edit key's parameter (a slider being dragged).
    using Held = std::function<bool(const QString& name)>;
    EditHistory(SimulationBridge* bridge, EditRouter* router, QWidget* host);

    void setLoader(Loader loader) { loader_ = std::move(loader); }
    /// How a load's undo puts back the document's source (LoadCommand::Snapshot).
    void setSourceSnapshot(LoadCommand::Snapshot snapshot) { snapshot_ = std::move(snapshot); }
    void setHeld(Held held) { held_ = std::move(held); }
    [[nodiscard]] const Held& held() const { return held_; }
    /// A load replaced `before` with the bridge's scenario: undoable (the first load is not: it
    /// only becomes the preset that Revert goes back to).
    void loaded(const core::Scenario& before, const QString& text);
    /// Applies target's tunables (the lanes' parameters, the run's settings, the true plant) as one
    /// undoable edit named text (Revert, Restore, the Ideal / Realistic switch).
    void applyAsEdit(const core::Scenario& target, const QString& text);
    /// The parameters of the scenario last loaded, as an undoable edit.
    void revertToPreset();
    /// The user let go of the control of `name`: the edit it made is complete.
    void released(const QString& name);
    /// True while an undo, a redo or applyAsEdit is being applied (its loads are not recorded).
    [[nodiscard]] bool isApplying() const { return applying_ > 0; }
    /// An "&Edit" menu after File with Undo and Redo; Revert to preset in File after "Save as".
    void addToMenus(QMenuBar* bar) const;

    [[nodiscard]] QUndoStack* stack() const { return stack_; }
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    QAction* revert = nullptr;

signals:
    void message(const QString& text, int timeoutMs);

private:
    void edited(const core::Scenario& before, const QString& key, const QString& text);
    void applyTunables(const core::Scenario& target);
    void load(const core::Scenario& s, const core::Scenario& preset);

    SimulationBridge* bridge_;
    EditRouter* router_;
    QUndoStack* stack_;
    Loader loader_;
    LoadCommand::Snapshot snapshot_;
    Held held_;
    core::Scenario preset_;
    bool havePreset_ = false;
    int applying_ = 0;
};

}  // namespace hsmc::ui
