// SPDX-License-Identifier: MIT
// The batch kernel at two doubles a vector: x86-64's baseline SSE2, for every CPU (built with
// -ffp-contract=off and no -m flag: see core/CMakeLists.txt).
#define HSMC_PACK_ISA sse2
#define HSMC_PACK_WIDTH 2
#include "batch/PendubotPackKernel.h"

namespace hsmc::core::detail {

void stepPendubotPackSse2(PendubotPack& pack)
{
    sse2::Lanes::stepAll(pack);
}

}  // namespace hsmc::core::detail
