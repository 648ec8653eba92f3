// SPDX-License-Identifier: MIT
#include "EditHistory.h"

#include "LoadCommand.h"
#include "TuningCommand.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QUndoStack>
#include <QWidget>

namespace hsmc::ui {

namespace {
// A command pushed while the stack holds it as the top one, or nullptr.
TuningCommand* topTuning(QUndoStack* stack)
{
    if (stack->index() == 0) return nullptr;
    const QUndoCommand* c = stack->command(stack->index() - 1);
    if (!c || c->id() != TuningCommand::kId) return nullptr;
    return const_cast<TuningCommand*>(static_cast<const TuningCommand*>(c));
}

struct Applying {
    int& n;
    explicit Applying(int& count) : n(count) { ++n; }
    ~Applying() { --n; }
    Applying(const Applying&) = delete;
    Applying& operator=(const Applying&) = delete;
};
}  // namespace

EditHistory::EditHistory(SimulationBridge* bridge, EditRouter* router, QWidget* host)
    : QObject(host), bridge_(bridge), router_(router), stack_(new QUndoStack(this))
{
    undo = stack_->createUndoAction(this, tr("Undo"));
    undo->setObjectName(QStringLiteral("actionUndo"));
    undo->setShortcut(QKeySequence(tr("Ctrl+Z")));
    redo = stack_->createRedoAction(this, tr("Redo"));
    redo->setObjectName(QStringLiteral("actionRedo"));
    redo->setShortcut(QKeySequence(tr("Ctrl+Shift+Z")));
    revert = new QAction(tr("&Revert to preset"), this);
    revert->setObjectName(QStringLiteral("actionRevertToPreset"));
    revert->setStatusTip(tr("Back to the parameters of the preset last loaded, from now on (undoable)"));
    for (QAction* a : {undo, redo, revert}) host->addAction(a);
    connect(revert, &QAction::triggered, this, &EditHistory::revertToPreset);
    connect(router_, &EditRouter::changed, this, &EditHistory::edited);
}

void EditHistory::addToMenus(QMenuBar* bar) const
{
    const QList<QAction*> menus = bar->actions();
    auto* edit = new QMenu(tr("&Edit"), bar);
    edit->setObjectName(QStringLiteral("editMenu"));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(revert);
    bar->insertMenu(menus.size() > 1 ? menus[1] : nullptr, edit);
    if (menus.isEmpty() || !menus[0]->menu()) return;
    QMenu* file = menus[0]->menu();
    // After "Save preset as…", where the preset's other actions are.
    const QList<QAction*> items = file->actions();
    for (int i = 0; i < items.size(); ++i)
        if (items[i]->objectName() == QStringLiteral("actionSaveAs")) {
            file->insertAction(i + 1 < items.size() ? items[i + 1] : nullptr, revert);
            return;
        }
    file->addAction(revert);
}

void EditHistory::edited(const core::Scenario& before, const QString& key, const QString& text)
{
    if (isApplying()) return;  // an undo or a redo going through the router
    const QString name = key.section(QLatin1Char('@'), 0, 0);
    const bool held = held_ && held_(name);
    auto* c = new TuningCommand(before, bridge_->scenario(), key, text, true,
                                [this](const core::Scenario& s) { applyTunables(s); });
    c->setOpen(held);
    stack_->push(c);  // merges into an open command of the same key (a drag)
}

void EditHistory::released(const QString& name)
{
    if (TuningCommand* top = topTuning(stack_); top && top->key().section(QLatin1Char('@'), 0, 0) == name)
        top->setOpen(false);
}

void EditHistory::applyTunables(const core::Scenario& target)
{
    const Applying guard(applying_);
    router_->applyTunables(target);
}

void EditHistory::load(const core::Scenario& s, const core::Scenario& preset)
{
    const Applying guard(applying_);
    QString error;
    if (!loader_ || !loader_(s, &error)) {
        emit message(tr("Could not load: %1").arg(error), 8000);
        return;
    }
    preset_ = preset;
}

void EditHistory::loaded(const core::Scenario& before, const QString& text)
{
    if (isApplying()) return;
    const bool first = !havePreset_;
    const core::Scenario presetBefore = preset_;
    preset_ = bridge_->scenario();
    havePreset_ = true;
    if (first) return;
    // The document has not taken the new source yet (the file is set once the load succeeded):
    // what it holds now is the source before.
    stack_->push(new LoadCommand(
        before, presetBefore, preset_, text, [this](const core::Scenario& s, const core::Scenario& p) { load(s, p); },
        snapshot_ ? snapshot_() : LoadCommand::Restore{}, snapshot_));
}

void EditHistory::applyAsEdit(const core::Scenario& target, const QString& text)
{
    core::Scenario after = bridge_->scenario();
    if (after.plant != target.plant) return;
    for (std::size_t lane = 0; lane < after.lanes.size() && lane < target.lanes.size(); ++lane)
        after.lanes[lane].params = target.lanes[lane].params;
    after.sim = target.sim;
    after.truePlant = target.truePlant;
    stack_->push(new TuningCommand(bridge_->scenario(), after, {}, text, false,
                                   [this](const core::Scenario& s) { applyTunables(s); }));
}

void EditHistory::revertToPreset()
{
    if (havePreset_) applyAsEdit(preset_, tr("revert to preset"));
}

}  // namespace hsmc::ui
