#pragma once
// hsmc-cli's commands, kept out of main() so the main stays a thin shell.
// Exit codes: 0 success, 1 a file could not be written, 2 bad input (nothing written),
// 3 the run diverged, fell or the law became singular (the trace up to that point is written).
#include <QStringList>

namespace hsmc::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitIo = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitDiverged = 3;

/// Runs `hsmc-cli <args>` (args without the program name).
int runCli(const QStringList& args);

}  // namespace hsmc::app
