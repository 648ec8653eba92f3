// SPDX-License-Identifier: MIT
#pragma once
// AppliedParamsFilter: when the parameters the simulation reports as applied (the bridge's
// paramsApplied) are shown in the panels. A report equal to what the lab last sent is shown at
// once. One that differs is either late — edits sent since have not been applied yet, and a
// newer report will follow — or final — the simulation holds something else than was sent; it is
// shown once no report has followed it for a short grace period (100 ms, five of the bridge's
// report periods). So a burst of edits never makes a control jump back to an older value, and the
// panel never keeps showing a value the simulation does not hold.
//
// It holds no widget. GUI thread only.
#include "bridge/SimulationBridge.h"

#include <QObject>

class QTimer;

namespace hsmc::ui {

class AppliedParamsFilter : public QObject {
    Q_OBJECT
public:
    /// bridge: where what was sent is read (scenario()); graceMs: how long a report that differs
    /// from it waits for a newer one.
    explicit AppliedParamsFilter(const SimulationBridge* bridge, QObject* parent = nullptr, int graceMs = 100);

    /// Whether two parameter sets are the same (every field a controller reads).
    [[nodiscard]] static bool same(const core::ControllerParams& a, const core::ControllerParams& b);

public slots:
    /// A report of lane 0 or 1 (connect SimulationBridge::paramsApplied here).
    void report(int lane, const hsmc::core::ControllerParams& params);

signals:
    /// Show these as what lane `lane` holds.
    void show(int lane, const hsmc::core::ControllerParams& params);

private:
    const SimulationBridge* bridge_;
    core::ControllerParams pending_[2];
    QTimer* timer_[2] = {nullptr, nullptr};
};

}  // namespace hsmc::ui
