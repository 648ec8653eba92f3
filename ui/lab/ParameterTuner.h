// SPDX-License-Identifier: MIT
#pragma once
// ParameterTuner: tuning from the keyboard with the parameter dock hidden (presentation mode),
// and the parameter being tuned shown large over the plots.
//
// Tab / Shift+Tab select the next / previous tunable of the ParameterPanel (in the panel's
// order: c_i, lambda_i, k, eta, dbar_i, k1, S_scale, A, Ts); Up / Down step it by its control's
// arrow step (what Up / Down in its spin box do) and Page Up / Page Down by its slider's page step.
// A step moves the panel's own control, so the edit leaves the panel as a slider edit does
// (ParameterSlider::edited → ParameterPanel::parameterEdited / simulationEdited → the
// EditRouter): the same target ("Apply to"), the same checks, the same marks. There is no
// second route to the simulation.
//
// The overlay (a label over the plots) names the selected parameter, its value and the lanes
// it applies to; it shows on a selection or an edit, from a key or from the panel, and fades
// after a few seconds. The actions only work while active (setActive). GUI thread only.
#include <QObject>
#include <QString>

class QAction;
class QLabel;
class QTimer;
class QWidget;

namespace hsmc::ui {

class ParameterPanel;
class ParameterSlider;

class ParameterTuner : public QObject {
    Q_OBJECT
public:
    /// panel: where the controls are; overlayHost: the widget the label floats over (the plots);
    /// shortcutHost: the window that owns the shortcuts.
    ParameterTuner(ParameterPanel* panel, QWidget* overlayHost, QWidget* shortcutHost);

    /// On: the keys tune and the overlay shows; off: both are gone.
    void setActive(bool on);
    [[nodiscard]] bool active() const { return active_; }
    /// The key of the selected parameter ("eta", "c1", …), empty when there is none.
    [[nodiscard]] QString selected() const { return selected_; }
    /// Selects by key; false when the panel has no such control.
    bool select(const QString& key);
    /// The next (+1) or previous (−1) parameter, wrapping.
    void cycle(int direction);
    /// Steps the selected parameter: by its arrow step (page = false) or its slider's page step.
    void nudge(int steps, bool page = false);

    /// The label over the plots ("η = 1.500 · both controllers").
    [[nodiscard]] QLabel* overlay() const { return overlay_; }
    /// Next, previous, up, down, page up, page down (for the View menu).
    [[nodiscard]] QList<QAction*> actions() const { return actions_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    [[nodiscard]] QList<ParameterSlider*> controls() const;
    [[nodiscard]] ParameterSlider* current() const;
    void showOverlay();
    void placeOverlay();

    ParameterPanel* panel_;
    QWidget* host_;
    QLabel* overlay_ = nullptr;
    QTimer* fade_ = nullptr;
    QList<QAction*> actions_;
    QString selected_;
    bool active_ = false;
};

}  // namespace hsmc::ui
