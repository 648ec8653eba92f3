// SPDX-License-Identifier: MIT
#include "ReferenceRun.h"

#include "LabActions.h"
#include "MetricsTable.h"
#include "PlotPanel.h"

#include <QAction>

#include <algorithm>

namespace hsmc::ui {

ReferenceRun::ReferenceRun(PlotPanel* plots, MetricsTable* metrics, QObject* parent)
    : QObject(parent), plots_(plots), metrics_(metrics)
{
}

void ReferenceRun::wire(const LabActions& actions)
{
    connect(actions.keepReference, &QAction::triggered, this, [this] {
        if (!keep()) emit changed(active(), tr("Nothing has run yet: no reference kept"));
    });
    connect(actions.clearReference, &QAction::triggered, this, &ReferenceRun::clear);
    connect(actions.autoReference, &QAction::toggled, this, &ReferenceRun::setAutomatic);
    automatic_ = actions.autoReference->isChecked();
}

bool ReferenceRun::active() const
{
    return plots_->hasReference();
}

bool ReferenceRun::keep()
{
    if (!plots_->plant() || !plots_->keepReference()) return false;
    metrics_->keepReference();
    plantId_ = std::string(plots_->plant()->id());
    const double t = std::max(plots_->reference(0).endTime(), plots_->reference(1).endTime());
    emit changed(true,
                 tr("Reference kept: the run up to t = %1 s, drawn pale under the live curves (Shift+G clears it)")
                     .arg(t, 0, 'f', 2));
    return true;
}

void ReferenceRun::clear()
{
    if (!active() && !metrics_->hasReference()) return;
    plots_->clearReference();
    metrics_->clearReference();
    plantId_.clear();
    emit changed(false, tr("Reference cleared"));
}

void ReferenceRun::runEnding()
{
    if (automatic_) keep();
}

void ReferenceRun::plantLoaded(const std::string& plantId)
{
    if (active() && plantId != plantId_) {
        plots_->clearReference();
        metrics_->clearReference();
        plantId_.clear();
        emit changed(false, tr("Reference cleared: it was a run of another plant"));
    }
}

}  // namespace hsmc::ui
