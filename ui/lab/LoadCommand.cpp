// SPDX-License-Identifier: MIT
#include "LoadCommand.h"

#include <utility>

namespace hsmc::ui {

LoadCommand::LoadCommand(core::Scenario before, core::Scenario presetBefore, core::Scenario after, const QString& text,
                         Load load, Restore sourceBefore, Snapshot snapshot)
    : before_(std::move(before)),
      presetBefore_(std::move(presetBefore)),
      after_(std::move(after)),
      load_(std::move(load)),
      sourceBefore_(std::move(sourceBefore)),
      snapshot_(std::move(snapshot))
{
    setText(text);
}

void LoadCommand::undo()
{
    if (snapshot_) sourceAfter_ = snapshot_();  // the source as the load left it (a save since included)
    load_(before_, presetBefore_);
    if (sourceBefore_) sourceBefore_();
}

void LoadCommand::redo()
{
    if (std::exchange(skipRedo_, false)) return;
    load_(after_, after_);
    if (sourceAfter_) sourceAfter_();
}

}  // namespace hsmc::ui
