// SPDX-License-Identifier: MIT
// Fuzz target: the .fis and .fll readers behind the fuzzy editor's Import… and `hsmc-cli fuzzy
// import`. Invariants: never crash; a refusal has a message; an accepted file holds parameters
// validate() accepts, and writing them and reading that back gives the same bits.
#include "io/FuzzyGainFile.h"

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {
bool same(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace hsmc::core;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (auto format : {FuzzyFileFormat::Fis, FuzzyFileFormat::Fll}) {
        const auto got = FuzzyGainFile::read(text, format);
        if (!got.ok()) {
            if (got.message().empty()) std::abort();
            continue;
        }
        const auto again = FuzzyGainFile::write(got.fuzzy, got.sScale, format);
        if (!again) std::abort();  // accepted parameters are valid
        const auto back = FuzzyGainFile::read(*again, format);
        if (!back.ok() || !same(back.sScale, got.sScale) || !same(back.fuzzy.k1, got.fuzzy.k1)) std::abort();
        for (int j = 0; j < kFuzzySets; ++j)
            if (!same(back.fuzzy.peaks[j], got.fuzzy.peaks[j]) || !same(back.fuzzy.centres[j], got.fuzzy.centres[j]))
                std::abort();
    }
    return 0;
}
