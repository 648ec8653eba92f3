// SPDX-License-Identifier: MIT
#include "control/HierarchicalSurfaces.h"

namespace hsmc::core {

SubVec HierarchicalSurfaces::alpha(const ControllerParams& p)
{
    SubVec a{};
    a[p.n - 1] = 1.0;
    for (int i = p.n - 2; i >= 0; --i) a[i] = a[i + 1] * p.lambda[i];
    return a;
}

SurfaceValues HierarchicalSurfaces::evaluate(const ControllerParams& p, const State& x)
{
    SurfaceValues v;
    v.alpha = alpha(p);
    for (int i = 0; i < p.n; ++i) v.s[i] = p.c[i] * x[2 * i] + x[2 * i + 1];
    v.layers[0] = v.s[0];
    for (int i = 1; i < p.n; ++i) v.layers[i] = p.lambda[i - 1] * v.layers[i - 1] + v.s[i];
    v.Sn = v.layers[p.n - 1];
    return v;
}

}  // namespace hsmc::core
