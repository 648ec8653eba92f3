// SPDX-License-Identifier: MIT
#include "metrics/Metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsmc::core {

double Metrics::settlingTimeAll() const
{
    double worst = 0.0;
    for (int j = 0; j < states; j += 2) {
        if (std::isnan(settlingTime[j])) return std::numeric_limits<double>::quiet_NaN();
        worst = std::max(worst, settlingTime[j]);
    }
    return worst;
}

}  // namespace hsmc::core
