// SPDX-License-Identifier: MIT
#include "sim/KickPulse.h"

#include "model/Format.h"

#include <algorithm>
#include <cmath>

namespace hsmc::core {

namespace {
// "joint 2" for the key "joint2" (x1 of the cart pendulum is joint 2: numbered by coordinate it
// would be misread), "the cart" for "cart".
std::string jointText(const Plant& plant, int joint)
{
    const std::string key(plant.jointKey(joint));
    return key.rfind("joint", 0) == 0 ? "joint " + key.substr(5) : "the " + key;
}
}  // namespace

std::optional<std::string> checkKick(const Event& e, const Plant& plant, double ts)
{
    const std::string where = "event @" + std::to_string(e.sample) + " kick: ";
    if (e.kind != EventKind::Kick) return where + "not a kick";
    const int n = plant.subsystems();
    if (e.joint < 0 || e.joint >= n)
        return where + "joint=" + num(e.joint) + " is not a coordinate of the " + std::string(plant.displayName()) +
               " (0 … " + num(n - 1) + ")";
    if (!std::isfinite(e.size)) return where + "size=" + num(e.size) + " is not a finite number";
    if (!std::isfinite(e.duration) || !(e.duration > 0.0) || e.duration > kMaxKickDuration)
        return where + "duration=" + num(e.duration) + " is not between 0 and " + num(kMaxKickDuration) + " s";
    if (std::round(e.duration / ts) < 1.0)
        return where + "duration=" + num(e.duration) + " s is shorter than half a sample (Ts = " + num(ts) +
               " s): a kick lasts whole samples";
    return std::nullopt;
}

KickPulse startKick(const Event& e, double ts)
{
    const auto samples = static_cast<std::uint64_t>(std::max(1.0, std::round(e.duration / ts)));
    return KickPulse{e.joint, e.size, e.sample + samples};
}

bool kickForce(std::vector<KickPulse>& pulses, std::uint64_t k, SubVec& Q)
{
    Q = SubVec{};
    if (pulses.empty()) return false;
    std::erase_if(pulses, [k](const KickPulse& p) { return p.end <= k; });
    for (const KickPulse& p : pulses) Q[p.joint] += p.size;
    return !pulses.empty();
}

void addGeneralisedForce(const Plant& plant, const SubVec& Q, const State& x, State& dxdt)
{
    const SubVec a = plant.forcedAcceleration(x, Q);
    for (int i = 0; i < plant.subsystems(); ++i) dxdt[2 * i + 1] += a[i];
}

std::string kickText(const Event& e, const Plant& plant)
{
    if (e.joint < 0 || e.joint >= plant.subsystems()) return "joint=" + num(e.joint);
    const bool force = plant.stateUnit(2 * e.joint) == "m";  // a force on a slider, a torque on a joint
    return jointText(plant, e.joint) + ": " + num(e.size) + (force ? " N" : " N·m") + " for " + num(e.duration) + " s";
}

std::string describeKick(const Event& e, const Plant& plant)
{
    return "kick on " + kickText(e, plant);
}

}  // namespace hsmc::core
