// SPDX-License-Identifier: MIT
// Fuzz target: the CSV reader. Invariant: never crash; an accepted table is rectangular.
#include "io/Csv.h"

#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    std::string error;
    const auto table = hsmc::core::readCsv(in, error, {"controller"}, 10000);
    if (table) {
        std::size_t numeric = 0;
        for (bool t : table->isText) numeric += t ? 0 : 1;
        for (const auto& row : table->rows)
            if (row.size() != numeric) std::abort();
    } else if (error.empty()) {
        std::abort();
    }
    return 0;
}
