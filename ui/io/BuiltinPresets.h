// SPDX-License-Identifier: MIT
#pragma once
// BuiltinPresets: the presets compiled into hsmc_io (":/presets/<file>.json", listed in
// ui/io/CMakeLists.txt and resources/presets/README.md), in menu order, and the default preset
// of each plant — found by the plant id each file declares, not by its file name.
#include <QString>
#include <QStringList>

#include <string_view>

namespace hsmc::io {

class BuiltinPresets {
public:
    /// Resource paths, default first, then the paper's cases, then the paper-like variants.
    [[nodiscard]] static QStringList paths();
    /// The lab's default preset (the paper's Pendubot, k1 = 0.01).
    [[nodiscard]] static QString defaultPath();
    /// The first built-in preset (in menu order) whose "plant.id" is plantId; empty when none.
    [[nodiscard]] static QString defaultFor(std::string_view plantId);
};

}  // namespace hsmc::io
