// SPDX-License-Identifier: MIT
#pragma once
// KeyboardHandBack: Enter and Escape in any spin box of a main window (the lab's seed, the
// toolbar's duration — every field that is not a ClampingSpinBox, which does it itself) hand the
// keyboard back to the window, so its one-key shortcuts (Space, R, …) work again instead of
// typing into the field. Enter takes the typed value first (the box handles the key, then loses
// focus); Escape drops the typed text and shows the held value again. Dialogs keep their own
// Enter and Escape. One filter on the application, so a field made later (the parameter panel
// rebuilds its fields on every load) is covered too. GUI thread only.
#include <QObject>

namespace hsmc::ui {

class KeyboardHandBack : public QObject {
    Q_OBJECT
public:
    /// Installs the filter on the application once (later calls do nothing).
    static void install();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    using QObject::QObject;
};

}  // namespace hsmc::ui
