// SPDX-License-Identifier: MIT
#pragma once
// ReplayBar: the time slider over the recorded run (a tool bar under the plots).
//
// Dragging the slider pauses the simulation and shows the recorded run at that time: both
// animations take the pose recorded there (the same samples File ▸ Export run to CSV writes) and
// the data cursor's line moves to it in every plot, the plots panning to it when it lies outside
// the time axis shown. Play plays the recording back from there at the chosen rate (pose and
// cursor only; the simulation stays paused). "Continue from here" makes the scrubbed time the
// present: the run is simulated again from t = 0 with the recorded edits and kicks up to that
// sample — the samples alone do not hold the disturbance generator, the delay lines or the
// controllers' memory, so only a re-simulation continues the same run — and then goes on live.
// GUI thread only.
#include <QPointer>
#include <QToolBar>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QTimer;

namespace hsmc::ui {

class DataCursor;
class PlantView;
class PlotPanel;
class RunRecorder;
class SimulationBridge;

class ReplayBar : public QToolBar {
    Q_OBJECT
public:
    struct Parts {
        SimulationBridge* bridge;
        RunRecorder* recorder;
        PlotPanel* plots;
        DataCursor* cursor;
        PlantView* views[2];
    };
    explicit ReplayBar(const Parts& parts, QWidget* parent = nullptr);

    /// Shows the recorded run at time t (pauses the simulation first): what dragging the slider
    /// does. False when nothing is recorded near t.
    bool scrubTo(double t);
    /// The time shown (of the recorded sample nearest to what was asked), when scrubbed.
    [[nodiscard]] double scrubbedTime() const { return scrubbed_; }
    [[nodiscard]] bool scrubbed() const { return haveScrub_; }
    /// Continue from the scrubbed time: re-simulate up to it, then run on live (resume) or stay
    /// paused. False (with a message in the bar) when there is nothing to continue from.
    bool continueFromHere(bool resume = true);
    /// The run goes on live (the lab's Run): the slider follows its end again and the animations
    /// the newest sample. Called by the run itself, not inferred from a status report, which may
    /// still say "running" just after a scrub paused the run.
    void followLive();
    /// Plays the recording back from the scrubbed time at `rate` × real time (0: stop).
    void play(double rate);
    [[nodiscard]] bool playing() const;

    [[nodiscard]] QSlider* slider() const { return slider_; }
    [[nodiscard]] QAction* continueAction() const { return continue_; }
    [[nodiscard]] QAction* playAction() const { return play_; }

signals:
    /// A continue-from-here has reached its time t: the lab's panels should show what the
    /// simulation now holds.
    void continued(double t);
    void message(const QString& text, int timeoutMs);

private:
    void refreshRange();
    void playTick();
    void showTime();
    [[nodiscard]] double sliderTime(int value) const;
    [[nodiscard]] int sliderValue(double t) const;
    [[nodiscard]] double rate() const;

    Parts parts_;
    QSlider* slider_ = nullptr;
    QLabel* time_ = nullptr;
    QComboBox* rate_ = nullptr;
    QAction* play_ = nullptr;
    QAction* continue_ = nullptr;
    QTimer* rangeTimer_ = nullptr;
    QTimer* playTimer_ = nullptr;
    double first_ = 0.0, last_ = 0.0;  // the recorded range the slider spans
    double scrubbed_ = 0.0;
    bool haveScrub_ = false;
    bool settingSlider_ = false;  // the slider moved by the bar itself, not by the user
    qint64 playClock_ = 0;        // ms of the last play tick
};

}  // namespace hsmc::ui
