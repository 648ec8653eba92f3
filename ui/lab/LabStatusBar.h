// SPDX-License-Identifier: MIT
#pragma once
// LabStatusBar: the lab window's status bar — simulated time, the measured real-time factor
// against the requested rate, dropped samples, the frame time and the state of the run's
// recording — refreshed a few times a second by the window; messages go through showMessage().
// GUI thread only.
#include "bridge/SimulationBridge.h"

#include <QStatusBar>

class QLabel;

namespace hsmc::ui {

class RunRecorder;

class LabStatusBar : public QStatusBar {
    Q_OBJECT
public:
    explicit LabStatusBar(QWidget* parent = nullptr);

    /// The bridge's status and the mean frame time (ms).
    void showStatus(const BridgeStatus& status, double frameMs);
    /// The recording: seconds recorded, capped, or stopped by an error (its reason on hover).
    void showRecording(const RunRecorder& recorder);

    /// "2×", "0.25×", "As fast as possible" (0).
    [[nodiscard]] static QString rateText(double rate);

private:
    QLabel* time_ = nullptr;
    QLabel* rtf_ = nullptr;
    QLabel* dropped_ = nullptr;
    QLabel* frame_ = nullptr;
    QLabel* record_ = nullptr;
};

}  // namespace hsmc::ui
