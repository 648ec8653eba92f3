// SPDX-License-Identifier: MIT
#include "EditRouter.h"

#include <cmath>

namespace hsmc::ui {

EditRouter::EditRouter(SimulationBridge* bridge, QObject* parent) : QObject(parent), bridge_(bridge) {}

void EditRouter::editParameter(Target target, const QString& name, double value)
{
    QString error;
    if (!bridge_->setParameter(target, name.toStdString(), value, &error)) {
        emit refused(error);
        return;
    }
    emit accepted();
}

void EditRouter::editMismatch(Target target, core::MismatchTerm term)
{
    bridge_->setMismatch(target, term);
    emit accepted();
}

void EditRouter::editSimulation(const core::SimulationConfig& config)
{
    const double oldTs = bridge_->scenario().sim.ts;
    QString error;
    if (!bridge_->setSimulation(config, &error)) {
        emit refused(error);
        return;
    }
    emit accepted();
    if (std::abs(config.ts - oldTs) > 0.0) emit samplePeriodChanged(config.ts);
}

void EditRouter::editFuzzy(const core::FuzzyParams& fuzzy)
{
    QString error;
    if (!bridge_->setFuzzy(Target::Hrfsmc, fuzzy, &error)) {
        emit refused(error);
        return;
    }
    emit accepted();
}

}  // namespace hsmc::ui
