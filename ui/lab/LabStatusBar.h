// SPDX-License-Identifier: MIT
#pragma once
// LabStatusBar: the lab window's status bar — simulated time, the measured real-time factor
// against the requested rate, dropped samples, the frame time and the state of the run's
// recording — refreshed a few times a second by the window; messages go through showMessage().
// GUI thread only.
#include "bridge/SimulationBridge.h"

#include <QStatusBar>

class QLabel;
class QToolButton;

namespace hsmc::ui {

class RunRecorder;

class LabStatusBar : public QStatusBar {
    Q_OBJECT
public:
    explicit LabStatusBar(QWidget* parent = nullptr);

    /// The bridge's status and the mean frame time (ms).
    void showStatus(const BridgeStatus& status, double frameMs);
    /// The time of the newest sample drawn (s): called every frame, so it keeps up with the
    /// animation rather than with the simulation thread, which runs ahead of the screen.
    void showTime(double t);
    /// The recording: seconds recorded, capped, or stopped by an error (its reason on hover).
    void showRecording(const RunRecorder& recorder);

    /// "2×", "0.25×", "As fast as possible" (0).
    [[nodiscard]] static QString rateText(double rate);

    /// Whether the plots follow the run: when a zoom or pan holds them, a button says so and
    /// resumes following (like Z).
    void showFollowing(bool following);
    [[nodiscard]] QToolButton* followButton() const { return follow_; }

signals:
    void followRequested();

private:
    QToolButton* follow_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* rtf_ = nullptr;
    QLabel* dropped_ = nullptr;
    QLabel* frame_ = nullptr;
    QLabel* record_ = nullptr;
};

}  // namespace hsmc::ui
