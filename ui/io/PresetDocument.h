// SPDX-License-Identifier: MIT
#pragma once
// What a preset file holds, as values: the run (core::Scenario), the words for people, and the
// event log (schema 2) — and what loading one gives back.
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace hsmc::io {

/// The optional words for people a preset carries ("name", "description"); not part of the run.
struct PresetInfo {
    QString name;
    QString description;
};

/// A whole preset: the run, its words, and what changes during it.
struct PresetDocument {
    core::Scenario scenario;
    PresetInfo info;
    /// Parameter edits (later kicks) stamped by sample index (core/sim/EventLog.h); empty for a
    /// run that changes nothing.
    core::EventLog events;
    /// The signals of each plot row, by id of the plant's signal catalogue (core/sim/Signals.h),
    /// e.g. {{"x1"}, {"u", "u_eq"}}; empty: the lab's default rows (and no "plots" in the file).
    std::vector<std::vector<std::string>> plots;
};

/// The most plot rows a preset may ask for.
inline constexpr std::size_t kMaxPlotRows = 8;

struct PresetResult {
    std::optional<core::Scenario> scenario;       ///< set on success
    core::EventLog events;                        ///< the preset's events (schema 2); empty otherwise
    std::vector<std::vector<std::string>> plots;  ///< the plot rows' signal ids; empty: the defaults
    PresetInfo info;                              ///< the preset's name and description
    QString error;                                ///< set on failure: names the field and the problem
    /// Set when the file was written by an older HSMC Lab and was read through a migration:
    /// one sentence a caller can show ("… saving it writes schema 2").
    QString note;
    int schemaVersion = 0;  ///< the version the file declared (0 when unreadable)
    [[nodiscard]] bool ok() const { return scenario.has_value(); }
};

}  // namespace hsmc::io
