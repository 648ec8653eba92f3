// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli fuzzy`: HRFSMC's fuzzy gain out of the lab and back in, as a MATLAB .fis or a
// fuzzylite .fll file (how the gain is written: core/io/FuzzyGainExchange.h).
//   hsmc-cli fuzzy export [--preset FILE] [--gains LIST] [--k1 K] [--s-scale S] [--peaks …]
//                         [--centres …] [--format fis|fll] --out FILE|-
//   hsmc-cli fuzzy import FILE     prints the parameters (and a --gains list for `run`)
// Exit codes as for every command: 0, 1 the file could not be written, 2 bad input or a file
// without the lab's structure (the reason, with its line, on standard error).
#include <QStringList>

namespace hsmc::app {

/// Runs `hsmc-cli fuzzy <args>`; returns the exit code.
int cmdFuzzy(const QStringList& args);

}  // namespace hsmc::app
