// SPDX-License-Identifier: MIT
#include "UprightKeeper.h"

#include "AppliedParamsFilter.h"

namespace hsmc::ui {

UprightKeeper::UprightKeeper(const SimulationBridge* bridge, QObject* parent, double holdSeconds)
    : QObject(parent), bridge_(bridge), hold_(holdSeconds)
{
    connect(bridge, &SimulationBridge::paramsApplied, this, &UprightKeeper::applied);
    connect(bridge, &SimulationBridge::eventApplied, this, &UprightKeeper::event);
    connect(bridge, &SimulationBridge::statusChanged, this, &UprightKeeper::status);
    connect(bridge, &SimulationBridge::stopped, this, [this] { stopped_ = true; });
    connect(bridge, &SimulationBridge::cleared, this, &UprightKeeper::cleared);
}

void UprightKeeper::cleared()
{
    const core::Scenario& s = bridge_->scenario();
    if (s.plant != plant_) have_[0] = have_[1] = false;  // another plant: another n, other gains
    plant_ = s.plant;
    for (int lane = 0; lane < 2 && lane < static_cast<int>(s.lanes.size()); ++lane) {
        current_[lane] = s.lanes[lane].params;
        since_[lane] = 0.0;
    }
    stopped_ = false;
}

void UprightKeeper::applied(int lane, const core::ControllerParams& p)
{
    if (lane < 0 || lane > 1 || AppliedParamsFilter::same(p, current_[lane])) return;
    current_[lane] = p;
    since_[lane] = bridge_->status().simTime;  // refined by the edit's own time (event) if one follows
}

void UprightKeeper::event(double t, const core::Event& e)
{
    for (int lane = 0; lane < 2; ++lane)
        if (e.lanes & (1u << lane)) since_[lane] = t;
}

void UprightKeeper::status(const BridgeStatus& s)
{
    if (!s.running || stopped_) return;
    for (int lane = 0; lane < 2; ++lane)
        if (s.simTime - since_[lane] >= hold_) {
            good_[lane] = current_[lane];
            have_[lane] = true;
        }
}

}  // namespace hsmc::ui
