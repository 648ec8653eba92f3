// SPDX-License-Identifier: MIT
#pragma once
// ImageExportOptions: the size (mm or px) and the resolution of an exported plot or dashboard.
#include <QSize>
#include <QSizeF>

namespace hsmc::ui {

struct ImageExportOptions {
    enum class Unit { Millimetres, Pixels };
    QSizeF size{180.0, 120.0};  ///< in `unit`
    Unit unit = Unit::Millimetres;
    int dpi = 150;  ///< dots per inch: sizes fonts and lines, and px ↔ mm

    /// The size in pixels (PNG, SVG viewport) and in millimetres (PDF page).
    [[nodiscard]] QSize pixels() const;
    [[nodiscard]] QSizeF millimetres() const;
};

}  // namespace hsmc::ui
