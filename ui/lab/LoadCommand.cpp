// SPDX-License-Identifier: MIT
#include "LoadCommand.h"

#include <utility>

namespace hsmc::ui {

LoadCommand::LoadCommand(core::Scenario before, core::Scenario presetBefore, core::Scenario after, const QString& text,
                         Load load)
    : before_(std::move(before)),
      presetBefore_(std::move(presetBefore)),
      after_(std::move(after)),
      load_(std::move(load))
{
    setText(text);
}

void LoadCommand::undo()
{
    load_(before_, presetBefore_);
}

void LoadCommand::redo()
{
    if (std::exchange(skipRedo_, false)) return;
    load_(after_, after_);
}

}  // namespace hsmc::ui
