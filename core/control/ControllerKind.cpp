// SPDX-License-Identifier: MIT
#include "control/ControllerKind.h"

#include <array>
#include <stdexcept>
#include <string>

namespace hsmc::core {

namespace {
// Colours: matplotlib's tab10 blue, orange, green, red and purple, which read well on a
// projector and in print and stay apart from each other.
constexpr std::array<ControllerKind, 5> kKinds{{
    {"hrsmc", "HRSMC", 0x1f77b4, "hierarchical robust sliding mode control, constant switching gain eta"},
    {"hrfsmc", "HRFSMC", 0xff7f0e, "HRSMC with the fuzzy switching gain eta(S_n)"},
    {"lqr", "LQR", 0x2ca02c, "linear-quadratic regulator on the plant linearised at upright, u = -Kx"},
    {"smc", "SMC", 0xd62728, "conventional single-surface sliding mode control with a boundary layer"},
    {"super-twisting", "Super-twisting", 0x9467bd, "second-order (super-twisting) sliding mode control on S_n"},
}};
}  // namespace

std::span<const ControllerKind> controllerKinds()
{
    return kKinds;
}

const ControllerKind* findControllerKind(std::string_view id)
{
    for (const ControllerKind& k : kKinds)
        if (k.id == id) return &k;
    return nullptr;
}

std::string controllerIdList()
{
    std::string list;
    for (const ControllerKind& k : kKinds) {
        if (!list.empty()) list += ", ";
        list += k.id;
    }
    return list;
}

const ControllerKind& controllerKind(std::string_view id)
{
    if (const ControllerKind* k = findControllerKind(id)) return *k;
    throw std::invalid_argument("unknown controller '" + std::string(id) + "' (known: " + controllerIdList() + ")");
}

}  // namespace hsmc::core
