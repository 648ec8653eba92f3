// SPDX-License-Identifier: MIT
#pragma once
// TuningCommand: one undoable change of the tunables (controller parameters of both lanes and
// the run's settings) — an edit, a revert to the preset, a restore of the last upright settings.
// Undo and redo hand the scenario to apply to `apply` (EditRouter::applyTunables: the edit route,
// from the current time on, the trace is not rewound). Successive edits of the same key merge
// while the command is open (a slider drag: open until its release), so a drag is one step.
// GUI thread only.
#include "sim/Scenario.h"

#include <QString>
#include <QUndoCommand>

#include <functional>

namespace hsmc::ui {

class TuningCommand : public QUndoCommand {
public:
    using Apply = std::function<void(const core::Scenario& target)>;
    /// before/after: the scenario before and after the change. applied: the change already took
    /// effect (an edit the user made), so the stack's first redo does nothing.
    TuningCommand(core::Scenario before, core::Scenario after, QString key, const QString& text, bool applied,
                  Apply apply);

    static constexpr int kId = 0x7475;  // "tu"
    [[nodiscard]] int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;
    void undo() override;
    void redo() override;

    /// While open, a following command of the same key merges into this one.
    void setOpen(bool open) { open_ = open; }
    [[nodiscard]] bool isOpen() const { return open_; }
    [[nodiscard]] const QString& key() const { return key_; }
    [[nodiscard]] const core::Scenario& before() const { return before_; }
    [[nodiscard]] const core::Scenario& after() const { return after_; }

private:
    core::Scenario before_, after_;
    QString key_;
    bool skipRedo_;
    bool open_ = false;
    Apply apply_;
};

}  // namespace hsmc::ui
