// SPDX-License-Identifier: MIT
#pragma once
// The summary of a finished study (core::summarise) as the three files `hsmc-cli study` writes:
// summary.json (numbers for scripts), summary.md and summary.html (the same tables for people).
// Pure text: no wall time, host or thread count, so two runs of one study give the same bytes.
#include "study/StudyStats.h"

#include <QByteArray>

namespace hsmc::app {

class StudySummaryFiles {
public:
    [[nodiscard]] static QByteArray json(const core::StudySpec& s, const core::StudySummary& summary);
    [[nodiscard]] static QByteArray markdown(const core::StudySpec& s, const core::StudySummary& summary);
    [[nodiscard]] static QByteArray html(const core::StudySpec& s, const core::StudySummary& summary);
};

}  // namespace hsmc::app
