// SPDX-License-Identifier: MIT
#pragma once
// BoundedReader: reads an input file (a preset, the comment block of a trace CSV, an autosave)
// with a bound on its size whatever the file is, so no input can grow memory without limit or
// block the program:
// - a regular file or a Qt resource is refused when larger than the bound, before reading;
// - anything else (/dev/zero, a terminal, a FIFO, /dev/stdin, a process substitution
//   <(…)) is opened non-blocking and read at most bound + 1 bytes; a FIFO with no writer reads
//   as empty at once, and one whose writer stays silent for the idle timeout is refused;
// - a folder is refused.
// QFile::readAll() does none of this: it reads /dev/zero until memory runs out and blocks on
// a FIFO with no writer. GUI or any thread; no state.
#include <QByteArray>
#include <QString>

#include <functional>
#include <optional>

namespace hsmc::io {

class BoundedReader {
public:
    struct Limits {
        qint64 maxBytes = 1 << 20;                           ///< more than this is refused ("too large")
        int idleTimeoutMs = 10'000;                          ///< a FIFO or device silent this long is refused
        QString what = QStringLiteral("this kind of file");  ///< for "too large for …": "a preset"
        /// When set, reading stops early once it returns true for the bytes read so far (e.g.
        /// the end of a CSV's comment block): the rest of the file is never read, and the size
        /// bound applies only to what was read.
        std::function<bool(const QByteArray&)> enough;
    };

    /// The bytes of path, or nullopt with *error set to a sentence naming the path (and the
    /// bound, when that is why): "/dev/zero is larger than 1 MiB, too large for a preset …".
    [[nodiscard]] static std::optional<QByteArray> read(const QString& path, const Limits& limits,
                                                        QString* error = nullptr);
};

}  // namespace hsmc::io
