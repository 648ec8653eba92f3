// SPDX-License-Identifier: MIT
#pragma once
// LabToolBar: the lab's toolbar — run, step and reset; the plant; the simulation rate; "stop at"
// a fixed duration; the plots' time window; overlay, the fuzzy editor, reset zoom and
// presentation mode (and the window's extras, e.g. the Kick button). It owns the choosers and says
// what the user picked; the window routes it.
// setPlant and setDuration never emit; setRate and setWindowSeconds choose as the user would.
// GUI thread only.
#include <QToolBar>

class QComboBox;
class QDoubleSpinBox;

namespace hsmc::ui {

class LabActions;

class LabToolBar : public QToolBar {
    Q_OBJECT
public:
    /// fuzzyEditor: the fuzzy dock's toggle action (shown after overlay).
    LabToolBar(LabActions& actions, QAction* fuzzyEditor, QWidget* parent = nullptr);

    /// The requested rate: 0.1 … 10 × real time, 0 = as fast as possible.
    [[nodiscard]] double rate() const;
    /// Selects the listed rate equal to `rate` (emits rateChanged when it changes).
    void setRate(double rate);
    /// The next faster (+1) or slower (−1) real-time rate; from "as fast as possible", 10×.
    void stepRate(int direction);

    void setPlant(const QString& plantId);
    [[nodiscard]] double duration() const;
    void setDuration(double seconds);
    /// The plots' time window, s (0: the whole run).
    [[nodiscard]] double windowSeconds() const;
    /// Selects the listed window equal to seconds (emits windowChanged); false when not listed.
    bool setWindowSeconds(double seconds);

    /// A widget of the window's after the view buttons (e.g. the Kick button), hidden in the demo
    /// layout like them (its action's shortcut still works there).
    void addExtra(QWidget* widget);
    /// Only what a demo needs (run, step, reset, plant, rate, presentation), or everything.
    void setDemoOnly(bool on);
    /// An action kept in the demo too (the Ideal / Realistic switch): beside the plant chooser.
    void addDemoAction(QAction* action);

signals:
    void plantChosen(const QString& plantId);
    void rateChanged(double rate);
    void durationChanged(double seconds);
    void windowChanged(double seconds);

private:
    QComboBox* plantBox_ = nullptr;
    QComboBox* rateBox_ = nullptr;
    QComboBox* windowBox_ = nullptr;
    QDoubleSpinBox* durationBox_ = nullptr;
    QList<QAction*> extras_;  // hidden by setDemoOnly
    QAction* demoSeparator_ = nullptr;
    QAction* plantSeparator_ = nullptr;  // after the plant chooser: the Ideal / Realistic switch goes before it
    QList<QAction*> demoHidden_, demoIconOnly_;
};

}  // namespace hsmc::ui
