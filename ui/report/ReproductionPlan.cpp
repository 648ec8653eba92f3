// SPDX-License-Identifier: MIT
#include "ReproductionPlan.h"

#include "plants/Plant.h"

#include <QSet>

#include <cmath>

namespace hsmc::report {

namespace {
constexpr ReproductionPlant kPlants[] = {
    {"pendubot", "torque on link 1", 2.0, 3.0},
    {"cart-double-pendulum", "force on the cart", 4.0, 5.0},
};
constexpr double kK1[] = {0.01, 5.0};
}  // namespace

ReproductionPlan::ReproductionPlan(std::vector<ReproductionSetting> settings) : settings_(std::move(settings)) {}

std::vector<ReproductionSetting> ReproductionPlan::standardSettings()
{
    ReproductionSetting def;
    def.id = QStringLiteral("default");
    def.title = QStringLiteral("default settings (mismatch term sgn, S_scale = 1)");
    def.presetInfix = QStringLiteral("paper");
    ReproductionSetting like;
    like.id = QStringLiteral("paper-like");
    like.title = QStringLiteral("paper-like settings (mismatch term none, S_scale = 0.001)");
    like.presetInfix = QStringLiteral("paper-like");
    return {def, like};
}

std::span<const ReproductionPlant> ReproductionPlan::plants()
{
    return kPlants;
}

std::span<const double> ReproductionPlan::k1Values()
{
    return kK1;
}

QString ReproductionPlan::k1Text(std::size_t k1)
{
    return QString::number(kK1[k1], 'g', 6);
}

QString ReproductionPlan::plantTitle(std::size_t plant)
{
    const auto name = core::makePlant(kPlants[plant].id)->displayName();
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

std::size_t ReproductionPlan::caseCount() const
{
    return settings_.size() * std::size(kPlants) * std::size(kK1);
}

ReproductionCase ReproductionPlan::caseAt(std::size_t index) const
{
    const std::size_t perSetting = std::size(kPlants) * std::size(kK1);
    return {index / perSetting, (index % perSetting) / std::size(kK1), index % std::size(kK1)};
}

std::size_t ReproductionPlan::caseIndex(std::size_t setting, std::size_t plant, std::size_t k1) const
{
    return (setting * std::size(kPlants) + plant) * std::size(kK1) + k1;
}

QString ReproductionPlan::presetPath(const ReproductionCase& c) const
{
    return QString(":/presets/%1-%2-k1-%3.json")
        .arg(QLatin1String(kPlants[c.plant].id), settings_[c.setting].presetInfix, k1Text(c.k1));
}

QString ReproductionPlan::caseTitle(const ReproductionCase& c) const
{
    return QString("%1, %2, k1 = %3").arg(plantTitle(c.plant), settings_[c.setting].id, k1Text(c.k1));
}

QString ReproductionPlan::tracePath(const ReproductionCase& c) const
{
    return QString("%1/%2-%3-k1-%4.csv")
        .arg(settings_[c.setting].id, QLatin1String(kPlants[c.plant].id), settings_[c.setting].presetInfix,
             k1Text(c.k1));
}

core::Scenario ReproductionPlan::scenario(const ReproductionCase& c, core::Scenario preset, double durationScale) const
{
    const ReproductionSetting& s = settings_[c.setting];
    preset.duration *= durationScale;
    if (s.seed) preset.sim.seed = *s.seed;
    for (auto& lane : preset.lanes) {
        if (s.mismatch) lane.params.mismatch = *s.mismatch;
        if (s.sScale) lane.params.sScale = *s.sScale;
    }
    return preset;
}

QString ReproductionPlan::problem() const
{
    if (settings_.empty()) return QStringLiteral("the plan has no settings");
    QSet<QString> ids;
    for (const auto& s : settings_) {
        // The id names a folder: keep it to one plain path segment.
        if (s.id.isEmpty() || s.id.contains(QLatin1Char('/')) || s.id.contains(QLatin1Char('\\')) ||
            s.id == QLatin1String(".") || s.id == QLatin1String(".."))
            return QString("setting '%1': its id must be one plain folder name").arg(s.id);
        if (ids.contains(s.id)) return QString("setting '%1' appears twice").arg(s.id);
        ids.insert(s.id);
        if (s.presetInfix.isEmpty()) return QString("setting '%1' names no built-in presets").arg(s.id);
        if (s.sScale && !(std::isfinite(*s.sScale) && *s.sScale > 0.0))
            return QString("setting '%1': S_scale must be a number > 0, got %2").arg(s.id).arg(*s.sScale);
    }
    return {};
}

}  // namespace hsmc::report
