// SPDX-License-Identifier: MIT
// Fuzz target: the preset loader (any schema version it reads). Invariant: never crash; a
// preset it accepts is a valid scenario, and writing it back (scenario, words, events and plot
// rows) and reading it again gives the same JSON text.
#include "Preset.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const auto result = hsmc::io::presetFromJson(json);
    if (result.ok()) {
        if (hsmc::core::validate(*result.scenario)) std::abort();
        const QByteArray again = hsmc::io::presetToJson({*result.scenario, result.info, result.events, result.plots});
        const auto reread = hsmc::io::presetFromJson(again);
        if (!reread.ok() ||
            hsmc::io::presetToJson({*reread.scenario, reread.info, reread.events, reread.plots}) != again)
            std::abort();
    } else if (result.error.isEmpty()) {
        std::abort();
    }
    return 0;
}
