// SPDX-License-Identifier: MIT
#include "TuningCommand.h"

#include <utility>

namespace hsmc::ui {

TuningCommand::TuningCommand(core::Scenario before, core::Scenario after, QString key, const QString& text,
                             bool applied, Apply apply)
    : before_(std::move(before)),
      after_(std::move(after)),
      key_(std::move(key)),
      skipRedo_(applied),
      apply_(std::move(apply))
{
    setText(text);
}

bool TuningCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const TuningCommand*>(other);  // same id(): a TuningCommand
    if (!open_ || key_.isEmpty() || o->key_ != key_) return false;
    after_ = o->after_;
    setText(o->text());
    open_ = o->open_;
    return true;
}

void TuningCommand::undo()
{
    apply_(before_);
}

void TuningCommand::redo()
{
    if (std::exchange(skipRedo_, false)) return;
    apply_(after_);
}

}  // namespace hsmc::ui
