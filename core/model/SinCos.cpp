// SPDX-License-Identifier: MIT
#include "model/SinCos.h"

#include <cmath>

namespace hsmc::core {

// Out of line on purpose: the scalar simulator and both builds of the batch kernel call this one
// function, so an argument beyond the polynomial's range gets the same bits on every path.
void sinCosLarge(double x, double& s, double& c)
{
    s = std::sin(x);
    c = std::cos(x);
}

}  // namespace hsmc::core
