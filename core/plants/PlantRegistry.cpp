// SPDX-License-Identifier: MIT
#include "plants/PlantRegistry.h"

#include "plants/CartDoublePendulum.h"
#include "plants/CartPole.h"
#include "plants/CartTriplePendulum.h"
#include "plants/FurutaPendulum.h"
#include "plants/Pendubot.h"
#include "plants/PlantOverrides.h"

#include <array>

namespace hsmc::core {

namespace {

std::shared_ptr<const Plant> makePendubot(const std::map<std::string, double>& overrides)
{
    Pendubot::Parameters p;
    using P = Pendubot::Parameters;
    applyOverrides(p, "pendubot", overrides,
                   {{"theta1", &P::theta1},
                    {"theta2", &P::theta2},
                    {"theta3", &P::theta3},
                    {"theta4", &P::theta4},
                    {"theta5", &P::theta5},
                    {"g", &P::g}});
    if (p.theta1 * p.theta2 - p.theta3 * p.theta3 <= 0.0)
        throw std::invalid_argument("Pendubot parameters need θ1·θ2 > θ3² (a positive-definite inertia)");
    return std::make_shared<Pendubot>(p);
}

std::shared_ptr<const Plant> makeCartDoublePendulum(const std::map<std::string, double>& overrides)
{
    CartDoublePendulum::Parameters p;
    using P = CartDoublePendulum::Parameters;
    applyOverrides(p, "cart-double-pendulum", overrides,
                   {{"M", &P::cartMass}, {"m1", &P::m1}, {"m2", &P::m2}, {"l1", &P::l1}, {"l2", &P::l2}, {"g", &P::g}});
    return std::make_shared<CartDoublePendulum>(p);
}

std::shared_ptr<const Plant> makeCartPole(const std::map<std::string, double>& overrides)
{
    CartPole::Parameters p;
    using P = CartPole::Parameters;
    applyOverrides(p, "cart-pole", overrides, {{"M", &P::cartMass}, {"m", &P::m}, {"l", &P::l}, {"g", &P::g}});
    return std::make_shared<CartPole>(p);
}

std::shared_ptr<const Plant> makeFurutaPendulum(const std::map<std::string, double>& overrides)
{
    FurutaPendulum::Parameters p;
    using P = FurutaPendulum::Parameters;
    applyOverrides(p, "furuta-pendulum", overrides,
                   {{"m1", &P::m1}, {"L1", &P::L1}, {"m2", &P::m2}, {"L2", &P::L2}, {"g", &P::g}});
    return std::make_shared<FurutaPendulum>(p);
}

std::shared_ptr<const Plant> makeCartTriplePendulum(const std::map<std::string, double>& overrides)
{
    CartTriplePendulum::Parameters p;
    using P = CartTriplePendulum::Parameters;
    applyOverrides(p, "cart-triple-pendulum", overrides,
                   {{"M", &P::cartMass},
                    {"m1", &P::m1},
                    {"m2", &P::m2},
                    {"m3", &P::m3},
                    {"l1", &P::l1},
                    {"l2", &P::l2},
                    {"l3", &P::l3},
                    {"g", &P::g}});
    return std::make_shared<CartTriplePendulum>(p);
}

// One row per plant, in menu order.
const std::array<PlantEntry, 5> kPlants{{
    {"pendubot", &makePendubot},
    {"cart-double-pendulum", &makeCartDoublePendulum},
    {"cart-pole", &makeCartPole},
    {"furuta-pendulum", &makeFurutaPendulum},
    {"cart-triple-pendulum", &makeCartTriplePendulum},
}};

}  // namespace

std::span<const PlantEntry> plantRegistry()
{
    return kPlants;
}

}  // namespace hsmc::core
