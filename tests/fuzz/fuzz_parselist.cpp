// SPDX-License-Identifier: MIT
// Fuzz target: the command line's list parsers (--x0 a,b,… and --gains name=value,…), and the
// named-parameter setter they feed. Invariant: never crash; whatever is accepted is finite and
// every accepted assignment either sets a valid parameter set or is refused with a message.
#include "control/ControllerParams.h"
#include "io/ParseList.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::string error;
    if (auto values = hsmc::core::parseNumberList(text, error)) {
        for (double v : *values)
            if (!std::isfinite(v)) std::abort();
    } else if (error.empty()) {
        std::abort();
    }
    error.clear();
    if (auto assignments = hsmc::core::parseAssignments(text, error)) {
        hsmc::core::ControllerParams p;
        p.n = 3;
        p.c = {1, 1, 1};
        p.lambda = {1, 1};
        for (const auto& [name, value] : *assignments) {
            if (!std::isfinite(value)) std::abort();
            if (!hsmc::core::setParameter(p, name, value) && hsmc::core::validate(p)) std::abort();
        }
    } else if (error.empty()) {
        std::abort();
    }
    return 0;
}
