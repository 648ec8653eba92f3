// SPDX-License-Identifier: MIT
#pragma once
// LoadCommand: an undoable replacement of the whole scenario — a plant switch or a preset load.
// Undo loads the scenario as it was before (plant, parameters with their edits, x0: the run
// restarts, as any load does); redo loads the new one again. GUI thread only.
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
    LoadCommand(core::Scenario before, core::Scenario presetBefore, core::Scenario after, const QString& text,
                Load load);

    void undo() override;
    void redo() override;

private:
    core::Scenario before_, presetBefore_, after_;
    bool skipRedo_ = true;
    Load load_;
};

}  // namespace hsmc::ui
