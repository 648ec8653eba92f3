// SPDX-License-Identifier: MIT
#include "ImageExportOptions.h"

#include <cmath>

namespace hsmc::ui {

namespace {
constexpr double kMmPerInch = 25.4;
}

QSize ImageExportOptions::pixels() const
{
    if (unit == Unit::Pixels)
        return {static_cast<int>(std::lround(size.width())), static_cast<int>(std::lround(size.height()))};
    return {static_cast<int>(std::lround(size.width() / kMmPerInch * dpi)),
            static_cast<int>(std::lround(size.height() / kMmPerInch * dpi))};
}

QSizeF ImageExportOptions::millimetres() const
{
    if (unit == Unit::Millimetres) return size;
    return {size.width() / dpi * kMmPerInch, size.height() / dpi * kMmPerInch};
}

}  // namespace hsmc::ui
