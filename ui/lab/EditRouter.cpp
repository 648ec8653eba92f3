// SPDX-License-Identifier: MIT
#include "EditRouter.h"

#include "widgets/LaneLabels.h"

#include <cmath>

namespace hsmc::ui {

namespace {
int targetIndex(Target t)
{
    return t == Target::Hrsmc ? 1 : (t == Target::Hrfsmc ? 2 : 0);
}
Target laneTarget(int lane)
{
    return lane == 0 ? Target::Hrsmc : Target::Hrfsmc;
}
}  // namespace

EditRouter::EditRouter(SimulationBridge* bridge, QObject* parent) : QObject(parent), bridge_(bridge) {}

QString EditRouter::describe(Target target, const QString& what) const
{
    if (target == Target::Both) return what;
    return QStringLiteral("%1: %2").arg(laneName(laneKind(bridge_->scenario(), target == Target::Hrsmc ? 0 : 1)), what);
}

void EditRouter::editParameter(Target target, const QString& name, double value)
{
    const core::Scenario before = bridge_->scenario();
    QString error;
    if (!bridge_->setParameter(target, name.toStdString(), value, &error)) {
        emit refused(error);
        return;
    }
    emit changed(before, QStringLiteral("%1@%2").arg(name).arg(targetIndex(target)),
                 describe(target, QStringLiteral("%1 = %2").arg(name, QString::number(value, 'g', 4))));
    emit accepted();
}

void EditRouter::editMismatch(Target target, core::MismatchTerm term)
{
    const core::Scenario before = bridge_->scenario();
    bridge_->setMismatch(target, term);
    emit changed(before, QStringLiteral("mismatch@%1").arg(targetIndex(target)),
                 describe(target, QStringLiteral("mismatch %1").arg(QString::fromUtf8(core::toString(term).data()))));
    emit accepted();
}

void EditRouter::editSimulation(const core::SimulationConfig& config)
{
    const core::Scenario before = bridge_->scenario();
    const double oldTs = before.sim.ts;
    QString error;
    if (!bridge_->setSimulation(config, &error)) {
        emit refused(error);
        return;
    }
    emit changed(before, QStringLiteral("simulation"), tr("simulation settings"));
    emit accepted();
    if (std::abs(config.ts - oldTs) > 0.0) emit samplePeriodChanged(config.ts);
}

void EditRouter::editTruePlant(const core::TruePlant& truth, const QString& key, const QString& text)
{
    const core::Scenario before = bridge_->scenario();
    QString error;
    if (!bridge_->setTruePlant(truth, &error)) {
        emit refused(tr("Real plant: %1").arg(error));
        return;
    }
    emit changed(before, QStringLiteral("true.%1").arg(key), tr("real plant: %1").arg(text));
    emit accepted();
}

void EditRouter::editFuzzy(const core::FuzzyParams& fuzzy)
{
    const core::Scenario before = bridge_->scenario();
    QString error;
    if (!bridge_->setFuzzy(Target::Hrfsmc, fuzzy, &error)) {
        emit refused(error);
        return;
    }
    emit changed(before, QStringLiteral("fuzzy"), describe(Target::Hrfsmc, tr("fuzzy sets")));
    emit accepted();
}

bool EditRouter::applyTunables(const core::Scenario& target)
{
    const core::Scenario& now = bridge_->scenario();
    if (now.plant != target.plant || now.lanes.size() != target.lanes.size()) return false;
    bool ok = true;
    for (int lane = 0; lane < 2 && lane < static_cast<int>(target.lanes.size()); ++lane) {
        const core::ControllerParams& want = target.lanes[lane].params;
        if (want.n != bridge_->scenario().lanes[lane].params.n) return false;
        QString error;
        // The fuzzy block as one edit: its peaks moved one by one could pass each other.
        const core::FuzzyParams& f = bridge_->scenario().lanes[lane].params.fuzzy;
        if (f.peaks != want.fuzzy.peaks || f.centres != want.fuzzy.centres || f.k1 != want.fuzzy.k1) {
            if (!bridge_->setFuzzy(laneTarget(lane), want.fuzzy, &error)) {
                emit refused(error);
                ok = false;
            }
        }
        for (const std::string& name : core::parameterNames(want.n)) {
            const auto v = core::getParameter(want, name);
            const auto held = core::getParameter(bridge_->scenario().lanes[lane].params, name);
            if (!v || (held && *held == *v)) continue;
            if (!bridge_->setParameter(laneTarget(lane), name, *v, &error)) {
                emit refused(error);
                ok = false;
            }
        }
        if (bridge_->scenario().lanes[lane].params.mismatch != want.mismatch)
            bridge_->setMismatch(laneTarget(lane), want.mismatch);
    }
    const core::SimulationConfig& sim = bridge_->scenario().sim;
    if (sim.ts != target.sim.ts || sim.amplitude != target.sim.amplitude || sim.disturbance != target.sim.disturbance ||
        sim.seed != target.sim.seed) {
        core::SimulationConfig c = sim;
        c.ts = target.sim.ts;
        c.amplitude = target.sim.amplitude;
        c.disturbance = target.sim.disturbance;
        c.seed = target.sim.seed;
        const double oldTs = sim.ts;
        QString error;
        if (!bridge_->setSimulation(c, &error)) {
            emit refused(error);
            ok = false;
        } else if (c.ts != oldTs) {
            emit samplePeriodChanged(c.ts);
        }
    }
    if (bridge_->scenario().truePlant != target.truePlant) {
        QString error;
        if (!bridge_->setTruePlant(target.truePlant, &error)) {
            emit refused(tr("Real plant: %1").arg(error));
            ok = false;
        }
    }
    if (ok) emit accepted();
    return ok;
}

}  // namespace hsmc::ui
