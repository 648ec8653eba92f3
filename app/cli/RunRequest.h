// SPDX-License-Identifier: MIT
#pragma once
// RunRequest: `hsmc-cli run`'s and `hsmc-cli bounds`' command lines read into a scenario, with
// every check the command makes before it starts (options, the preset, core::validate, the
// run's budget), and nothing else: no output is opened, nothing is printed, nothing is run. The
// commands (CliCommands.cpp) print what this returns and then run; a fuzz target
// (tests/fuzz/fuzz_cliopts.cpp) calls it as it is.
#include "Preset.h"
#include "RunBudget.h"
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <functional>
#include <optional>

namespace hsmc::app {

/// How --preset FILE is read: io::loadPreset for the command; a test or a fuzz target may read
/// from elsewhere.
using PresetLoader = std::function<io::PresetResult(const QString& path)>;

/// `hsmc-cli run <args>`, checked.
struct RunRequest {
    core::Scenario scenario;  ///< valid (core::validate), with every option applied
    core::EventLog events;    ///< the preset's events, applied by the run at their samples
    std::size_t lane = 0;     ///< the scenario's lane that runs (the first with --controller)
    QString controller;       ///< --controller, a known controller id
    QString csv;              ///< --csv: a path, or "-" for standard output
    io::RunBudget budget;     ///< the trace's budget (--max-samples, --max-bytes); s fits it
};

/// What reading a command line gave: a request, the help text, or a refusal.
template <typename Request>
struct Parsed {
    std::optional<Request> request;  ///< set: go on
    QString help;                    ///< set (request unset): --help was asked for; print it, exit 0
    QString error;                   ///< set (request unset): bad input, one sentence (exit 2)
    QStringList notes;               ///< to print first in any case ("<file>: read through a migration …")
};

/// `hsmc-cli run <args>` (args without "run").
[[nodiscard]] Parsed<RunRequest> parseRun(const QStringList& args, const PresetLoader& load = io::loadPreset);

/// `hsmc-cli bounds <args>`: the scenario whose slopes are to be checked.
[[nodiscard]] Parsed<core::Scenario> parseBounds(const QStringList& args, const PresetLoader& load = io::loadPreset);

}  // namespace hsmc::app
