// SPDX-License-Identifier: MIT
#pragma once
// UprightKeeper: per lane, the last parameter set under which that lane stayed within its
// envelope for at least holdSeconds (2 s) of simulated time — what "Restore the last settings
// that stayed upright" goes back to after a fall or a divergence.
//
// It listens to the bridge only: a set starts counting when the simulation reports it applied
// (paramsApplied, stamped by the edit's eventApplied time; a load or reset starts the clock at
// t = 0) and is kept once a running status reports simTime at least holdSeconds later with no
// stop in between. A stop freezes the clock until the next load or reset. A load of another plant
// forgets what was kept. GUI thread only; no widget.
#include "bridge/SimulationBridge.h"

#include <QObject>
#include <QString>

namespace hsmc::ui {

class UprightKeeper : public QObject {
    Q_OBJECT
public:
    explicit UprightKeeper(const SimulationBridge* bridge, QObject* parent = nullptr, double holdSeconds = 2.0);

    /// Whether lane 0 or 1 has a set that stayed upright long enough.
    [[nodiscard]] bool has(int lane) const { return lane >= 0 && lane < 2 && have_[lane]; }
    /// That set (meaningful when has(lane)).
    [[nodiscard]] const core::ControllerParams& last(int lane) const { return good_[lane]; }

private:
    void applied(int lane, const core::ControllerParams& p);
    void event(double t, const core::Event& e);
    void status(const BridgeStatus& s);
    void cleared();

    const SimulationBridge* bridge_;
    double hold_;
    core::ControllerParams current_[2];
    core::ControllerParams good_[2];
    double since_[2] = {0.0, 0.0};
    bool have_[2] = {false, false};
    bool stopped_ = false;
    std::string plant_;
};

}  // namespace hsmc::ui
