// SPDX-License-Identifier: MIT
#include "KeyboardHandBack.h"

#include "ClampingSpinBox.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMainWindow>
#include <QPointer>
#include <QSpinBox>
#include <QTimer>
#include <QWidget>

namespace hsmc::ui {

void KeyboardHandBack::install()
{
    auto* app = qApp;
    if (!app || app->findChild<KeyboardHandBack*>(QString(), Qt::FindDirectChildrenOnly)) return;
    app->installEventFilter(new KeyboardHandBack(app));
}

bool KeyboardHandBack::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::KeyPress) return false;
    auto* box = qobject_cast<QAbstractSpinBox*>(watched);
    if (!box || qobject_cast<ClampingSpinBox*>(box) || !qobject_cast<QMainWindow*>(box->window())) return false;
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Escape) {
        // The held value's text again; nothing is emitted (the value did not change).
        if (auto* i = qobject_cast<QSpinBox*>(box))
            i->setValue(i->value());
        else if (auto* d = qobject_cast<QDoubleSpinBox*>(box))
            d->setValue(d->value());
        box->clearFocus();
        return true;
    }
    if (key == Qt::Key_Return || key == Qt::Key_Enter) {
        // The box takes the typed value with this very key; the focus goes right after.
        QTimer::singleShot(0, box, [b = QPointer<QAbstractSpinBox>(box)] {
            if (b) b->clearFocus();
        });
    }
    return false;
}

}  // namespace hsmc::ui
