// SPDX-License-Identifier: MIT
#pragma once
// StrictJson: what QJsonDocument lets through although it is not valid JSON text (RFC 8259) or
// not text at all, found in a second pass over a document Qt has already parsed:
// - a key that appears twice in one object: Qt keeps the last one silently, so
//   `"duration": -1, "duration": 0.3` would load as 0.3 while another reader takes -1;
// - a raw control character (U+0000 … U+001F, a NUL included) inside a string: JSON requires
//   an escape, and Qt keeps the byte;
// - a lone UTF-16 surrogate escape (`"\ud800"` without its pair, or a lone `"\udc00"`): not a
//   character, so no UTF-8 file or other reader can hold it.
// Qt has no strict mode and no other JSON parser is in the dependency set, so this small
// scanner (it only walks tokens Qt accepted) is written here. Errors name the key path the way
// the preset reader does: `simulation.ts`, `lanes[0].c[1]`.
#include <QByteArray>
#include <QString>

#include <optional>

namespace hsmc::io {

class StrictJson {
public:
    /// The first problem in json (which QJsonDocument::fromJson accepted), or nullopt.
    [[nodiscard]] static std::optional<QString> check(const QByteArray& json);
};

}  // namespace hsmc::io
