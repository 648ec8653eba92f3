// SPDX-License-Identifier: MIT
// The batch kernel at four doubles a vector (AVX2; built with -mavx2 -mno-fma -ffp-contract=off:
// see core/CMakeLists.txt). Called only on a CPU that has AVX2 (batch/BatchPath.cpp checks).
#define HSMC_PACK_ISA avx2
#define HSMC_PACK_WIDTH 4
#include "batch/PendubotPackKernel.h"

namespace hsmc::core::detail {

void stepPendubotPackAvx2(PendubotPack& pack)
{
    avx2::Lanes::stepAll(pack);
}

}  // namespace hsmc::core::detail
