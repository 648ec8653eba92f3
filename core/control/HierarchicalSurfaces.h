// SPDX-License-Identifier: MIT
#pragma once
// The hierarchical sliding surfaces of SPEC §2 (eqs. 3 and 7):
//   s_i = c_i x_{2i−1} + x_{2i},   S_1 = s_1,   S_i = lambda_{i−1} S_{i−1} + s_i,
//   S_n = Σ alpha_i s_i with alpha_i = Π_{j=i}^{n−1} lambda_j and alpha_n = 1.
#include "control/ControllerParams.h"

namespace hsmc::core {

struct SurfaceValues {
    SubVec s{};       ///< subsystem surfaces s_i
    SubVec layers{};  ///< S_1 .. S_n
    SubVec alpha{};   ///< alpha_i
    double Sn = 0.0;  ///< top layer S_n
};

class HierarchicalSurfaces {
public:
    [[nodiscard]] static SubVec alpha(const ControllerParams& p);
    [[nodiscard]] static SurfaceValues evaluate(const ControllerParams& p, const State& x);
};

}  // namespace hsmc::core
