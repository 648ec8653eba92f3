// SPDX-License-Identifier: MIT
#pragma once
// The seeded mismatch sequence d_i(t_k) = A (2 r − 1) of SPEC §6, held over each sample.
// r is built from the top 53 bits of std::mt19937_64, whose output the C++ standard fixes,
// so one seed gives the same sequence with every compiler and library (std's distributions
// do not promise that).
#include "model/Types.h"

#include <cstdint>
#include <random>

namespace hsmc::core {

class Disturbance {
public:
    Disturbance() : gen_(1) {}
    explicit Disturbance(std::uint64_t seed) : gen_(seed) {}
    void reseed(std::uint64_t seed) { gen_.seed(seed); }

    /// The next sample: n values in [−amplitude, amplitude). The generator always advances by
    /// n draws, so switching the disturbance off and on does not shift the sequence.
    SubVec next(int n, double amplitude, bool on)
    {
        SubVec d{};
        for (int i = 0; i < n; ++i) {
            const double r = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
            d[i] = on ? amplitude * (2.0 * r - 1.0) : 0.0;
        }
        return d;
    }

private:
    std::mt19937_64 gen_;
};

}  // namespace hsmc::core
