// SPDX-License-Identifier: MIT
#include "AppliedParamsFilter.h"

#include <QTimer>

namespace hsmc::ui {

AppliedParamsFilter::AppliedParamsFilter(const SimulationBridge* bridge, QObject* parent, int graceMs)
    : QObject(parent), bridge_(bridge)
{
    for (int lane = 0; lane < 2; ++lane) {
        timer_[lane] = new QTimer(this);
        timer_[lane]->setSingleShot(true);
        timer_[lane]->setInterval(graceMs);
        connect(timer_[lane], &QTimer::timeout, this, [this, lane] { emit show(lane, pending_[lane]); });
    }
}

bool AppliedParamsFilter::same(const core::ControllerParams& a, const core::ControllerParams& b)
{
    return a.n == b.n && a.c == b.c && a.lambda == b.lambda && a.k == b.k && a.eta == b.eta && a.dbar == b.dbar &&
           a.mismatch == b.mismatch && a.sScale == b.sScale && a.fuzzy.peaks == b.fuzzy.peaks &&
           a.fuzzy.centres == b.fuzzy.centres && a.fuzzy.k1 == b.fuzzy.k1 && a.singularThreshold == b.singularThreshold;
}

void AppliedParamsFilter::report(int lane, const core::ControllerParams& params)
{
    if (lane < 0 || lane > 1) return;
    const auto& lanes = bridge_->scenario().lanes;
    if (static_cast<std::size_t>(lane) < lanes.size() && same(params, lanes[static_cast<std::size_t>(lane)].params)) {
        timer_[lane]->stop();  // an older, different report is superseded
        emit show(lane, params);
        return;
    }
    pending_[lane] = params;
    timer_[lane]->start();  // restarted by every newer report
}

}  // namespace hsmc::ui
