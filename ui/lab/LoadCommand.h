// SPDX-License-Identifier: MIT
#pragma once
// LoadCommand: an undoable replacement of the whole scenario — a plant switch or a preset load.
// Undo loads the scenario as it was before (plant, parameters with their edits, x0: the run
// restarts, as any load does); redo loads the new one again. With a Snapshot, each also puts back
// what the document said about its source (the preset file Save writes to, its name, what counts
// as saved): undoing the open of a file returns to the file before it. GUI thread only.
#include "sim/Scenario.h"

#include <QUndoCommand>

#include <functional>

namespace hsmc::ui {

class LoadCommand : public QUndoCommand {
public:
    /// s: the scenario to load; preset: the one "Revert to preset" goes back to from there.
    using Load = std::function<void(const core::Scenario& s, const core::Scenario& preset)>;
    /// The load already happened when the command is pushed: the stack's first redo does nothing.
    /// presetBefore: the preset before the load (after it, the loaded scenario is the preset).
    /// A snapshot of the document's source, as a function that puts it back.
    using Restore = std::function<void()>;
    using Snapshot = std::function<Restore()>;
    /// sourceBefore: the document's source before the load (empty: not restored); snapshot takes
    /// the one after it, at the first undo.
    LoadCommand(core::Scenario before, core::Scenario presetBefore, core::Scenario after, const QString& text,
                Load load, Restore sourceBefore = {}, Snapshot snapshot = {});

    void undo() override;
    void redo() override;

private:
    core::Scenario before_, presetBefore_, after_;
    bool skipRedo_ = true;
    Load load_;
    Restore sourceBefore_, sourceAfter_;
    Snapshot snapshot_;
};

}  // namespace hsmc::ui
