// SPDX-License-Identifier: MIT
#pragma once
// The core's text (std::string, std::string_view: UTF-8) as a QString, for every Qt-side file that
// shows or writes it — one definition instead of a copy in each file.
#include <QString>

#include <string_view>

namespace hsmc::io {

[[nodiscard]] inline QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

}  // namespace hsmc::io
