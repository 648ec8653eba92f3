// SPDX-License-Identifier: MIT
#pragma once
// Console: hsmc-cli's standard output and error. Output goes through io::SafeFile on the
// descriptor, so a failed write (a full disk behind a redirection, a closed terminal) is seen
// and turns into exit code 1 instead of a silent success.
#include <QString>

namespace hsmc::app {

class Console {
public:
    /// Writes text to standard output; false (after saying why on standard error) on failure.
    static bool out(const QString& text);
    /// Writes text to standard error (nothing else to report a failure to).
    static void err(const QString& text);
    /// Writes text to descriptor fd (1 or 2); false with *why set on failure.
    static bool write(int fd, const QString& text, QString* why = nullptr);
};

}  // namespace hsmc::app
