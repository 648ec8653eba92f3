// SPDX-License-Identifier: MIT
#include "ReplayBar.h"

#include "DataCursor.h"
#include "PlotPanel.h"
#include "RunRecorder.h"

#include "bridge/SimulationBridge.h"
#include "widgets/PlantView.h"

#include <QAction>
#include <QComboBox>
#include <QDateTime>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace hsmc::ui {

namespace {
constexpr int kSteps = 10000;  // slider positions over the recorded range
constexpr int kRangeMs = 250;  // how often the slider's range follows the recording
constexpr int kPlayMs = 40;    // play-back frame
const double kRates[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0};
}  // namespace

ReplayBar::ReplayBar(const Parts& parts, QWidget* parent) : QToolBar(tr("Replay"), parent), parts_(parts)
{
    setObjectName(QStringLiteral("replayBar"));
    setToolTip(tr("Replay: drag the slider to see the recorded run at any time"));

    play_ = addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Play back"));
    play_->setObjectName(QStringLiteral("actionReplayPlay"));
    play_->setCheckable(true);
    play_->setToolTip(
        tr("Play the recorded run back from the slider's time at the chosen rate (the simulation "
           "stays paused)"));
    connect(play_, &QAction::toggled, this, [this](bool on) { play(on ? rate() : 0.0); });

    rate_ = new QComboBox(this);
    rate_->setObjectName(QStringLiteral("replayRate"));
    for (double r : kRates) rate_->addItem(QStringLiteral("%1×").arg(r), r);
    rate_->setCurrentIndex(3);  // 1×
    rate_->setToolTip(tr("Play-back rate: simulated seconds per second"));
    addWidget(rate_);

    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName(QStringLiteral("replaySlider"));
    slider_->setRange(0, kSteps);
    slider_->setValue(kSteps);
    slider_->setMinimumWidth(200);
    slider_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    slider_->setToolTip(
        tr("The recorded run: drag to show the plants and the plots' cursor at that time (the "
           "simulation pauses)"));
    addWidget(slider_);
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (!settingSlider_) scrubTo(sliderTime(v));
    });

    time_ = new QLabel(this);
    time_->setObjectName(QStringLiteral("replayTime"));
    time_->setContentsMargins(8, 0, 8, 0);
    time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(QStringLiteral("t = 0000.000 s  ")));
    addWidget(time_);

    continue_ = addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), tr("Continue from here"));
    continue_->setObjectName(QStringLiteral("actionContinueFromHere"));
    continue_->setToolTip(
        tr("Make the slider's time the present: the run is simulated again from t = 0 with its "
           "edits and kicks up to that time, then goes on live from there"));
    continue_->setEnabled(false);
    connect(continue_, &QAction::triggered, this, [this] { continueFromHere(true); });
    setToolButtonStyle(Qt::ToolButtonTextBesideIcon);

    rangeTimer_ = new QTimer(this);
    connect(rangeTimer_, &QTimer::timeout, this, &ReplayBar::refreshRange);
    rangeTimer_->start(kRangeMs);
    playTimer_ = new QTimer(this);
    playTimer_->setTimerType(Qt::PreciseTimer);
    connect(playTimer_, &QTimer::timeout, this, &ReplayBar::playTick);

    connect(parts_.bridge, &SimulationBridge::cleared, this, [this] {
        play_->setChecked(false);
        haveScrub_ = false;
        refreshRange();
    });
    connect(parts_.bridge, &SimulationBridge::replayed, this, [this](double t) {
        haveScrub_ = false;
        parts_.plots->resetZoom();  // follow the run again from where it continues
        refreshRange();
        emit message(tr("Continued from t = %1 s: the run goes on from there").arg(t, 0, 'f', 3), 6000);
        emit continued(t);
    });
    refreshRange();
}

void ReplayBar::followLive()
{
    play(0.0);
    haveScrub_ = false;
    refreshRange();
}

double ReplayBar::sliderTime(int value) const
{
    return first_ + (last_ - first_) * static_cast<double>(value) / kSteps;
}

int ReplayBar::sliderValue(double t) const
{
    if (last_ <= first_) return kSteps;
    return static_cast<int>(std::lround(std::clamp((t - first_) / (last_ - first_), 0.0, 1.0) * kSteps));
}

double ReplayBar::rate() const
{
    return rate_->currentData().toDouble();
}

bool ReplayBar::playing() const
{
    return playTimer_->isActive();
}

void ReplayBar::refreshRange()
{
    const bool replaying = parts_.bridge->replaying();
    const bool any = parts_.recorder->count() > 0;
    slider_->setEnabled(any && !replaying);
    play_->setEnabled(any && !replaying);
    continue_->setEnabled(haveScrub_ && !replaying && parts_.recorder->eventsComplete());
    if (replaying) {
        time_->setText(tr("Re-simulating…"));
        return;
    }
    first_ = parts_.recorder->firstTime();
    last_ = parts_.recorder->lastTime();
    settingSlider_ = true;
    slider_->setValue(haveScrub_ ? sliderValue(scrubbed_) : kSteps);
    settingSlider_ = false;
    showTime();
}

void ReplayBar::showTime()
{
    if (!haveScrub_ && parts_.bridge->status().running) {
        // Following the live run: its time is in the status bar, a second copy here would lag it.
        time_->setText(tr("live"));
        time_->setToolTip(tr("The slider follows the run; drag it to look back"));
        return;
    }
    const double t = haveScrub_ ? scrubbed_ : last_;
    time_->setText(tr("t = %1 s").arg(t, 0, 'f', 3));
    time_->setToolTip(haveScrub_ ? tr("The recorded run at this time; the simulation is paused")
                                 : tr("The newest recorded sample"));
}

bool ReplayBar::scrubTo(double t)
{
    if (parts_.bridge->replaying() || !std::isfinite(t)) return false;
    if (parts_.bridge->status().running) parts_.bridge->pause();
    SamplePair p;
    if (!parts_.recorder->pairAt(t, &p)) return false;
    scrubbed_ = p.lane[0].t;
    haveScrub_ = true;
    for (int lane = 0; lane < 2; ++lane)
        if (parts_.views[lane]) parts_.views[lane]->setState(p.lane[lane].x, p.lane[lane].control.u, p.lane[lane].t);
    parts_.plots->showTime(scrubbed_);
    parts_.cursor->moveTo(scrubbed_);
    first_ = parts_.recorder->firstTime();
    last_ = parts_.recorder->lastTime();
    settingSlider_ = true;
    slider_->setValue(sliderValue(scrubbed_));
    settingSlider_ = false;
    continue_->setEnabled(parts_.recorder->eventsComplete());
    continue_->setToolTip(parts_.recorder->eventsComplete()
                              ? tr("Make t = %1 s the present: the run is simulated again from t = 0 with its edits "
                                   "and kicks up to then, then goes on live")
                                    .arg(scrubbed_, 0, 'f', 3)
                              : tr("This run has more edits than the recording keeps, so it cannot be simulated "
                                   "again exactly"));
    showTime();
    return true;
}

void ReplayBar::play(double rate)
{
    if (rate <= 0.0) {
        playTimer_->stop();
        if (play_->isChecked()) play_->setChecked(false);
        return;
    }
    if (!haveScrub_ || scrubbed_ >= last_) scrubTo(first_);  // from the start when at the end
    if (!haveScrub_) {
        play_->setChecked(false);
        return;
    }
    if (parts_.bridge->status().running) parts_.bridge->pause();
    playClock_ = QDateTime::currentMSecsSinceEpoch();
    playTimer_->start(kPlayMs);
    if (!play_->isChecked()) play_->setChecked(true);
}

void ReplayBar::playTick()
{
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const double wall = static_cast<double>(now - playClock_) * 1e-3;
    playClock_ = now;
    const double t = std::min(scrubbed_ + rate() * wall, last_);
    scrubTo(t);
    if (t >= last_) play(0.0);
}

bool ReplayBar::continueFromHere(bool resume)
{
    if (!haveScrub_ || parts_.bridge->replaying()) return false;
    if (!parts_.recorder->eventsComplete()) {
        emit message(tr("This run has more edits than the recording keeps: it cannot be simulated again exactly"),
                     8000);
        return false;
    }
    play(0.0);
    // Copies: the replay starts a new recording (cleared()), which replaces these.
    const core::Scenario start = parts_.recorder->scenario();
    const core::EventLog events = parts_.recorder->events();
    const double until = scrubbed_;
    QString why;
    if (!parts_.bridge->replay(start, events, until, resume, &why)) {
        emit message(tr("Cannot continue from t = %1 s: %2").arg(until, 0, 'f', 3).arg(why), 8000);
        return false;
    }
    refreshRange();
    return true;
}

}  // namespace hsmc::ui
