// SPDX-License-Identifier: MIT
#pragma once
// One lane of a scenario run with its trace written as CSV, exactly as `hsmc-cli run --csv`
// writes it: shared by `run` and by `study --cell` (whose trace must match a `run` of the cell's
// preset row for row).
#include "batch/RunAndMeasure.h"
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include "SafeFile.h"

#include <cstddef>

namespace hsmc::app {

/// Runs lane `lane` of s (s valid) with events, writing the trace into out (already open) and
/// committing it. False when the trace could not be written (out->errorString() says why); the
/// run's result is in *result either way.
bool runTraceCsv(const core::Scenario& s, const core::EventLog& events, std::size_t lane, io::SafeFile& out,
                 core::RunResult* result);

}  // namespace hsmc::app
