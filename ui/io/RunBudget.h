// SPDX-License-Identifier: MIT
#pragma once
// RunBudget: how much one run may produce — samples per controller and bytes written — for
// each kind of output, stated in one place (the README's "Budgets" lists the same numbers).
// A run over its budget is refused before it starts, with a message that names the budget and
// how to raise it; the byte budget is also enforced while writing (SafeFile::setByteBudget),
// since how many bytes a row takes depends on its numbers.
//
//   CLI trace (hsmc-cli run --csv): 10 000 000 samples, 2 GiB — raise with --max-samples and
//     --max-bytes. (The paper's cases are 5 001 and 6 001 samples; 10^7 is 2.8 h at Ts = 1 ms.)
//   Dashboard export (hsmc-lab --export): 10 000 000 samples per controller.
//   Lab recording (File ▸ Export run to CSV): 1.25 GiB of raw samples for both controllers;
//     a live run may go on for ever, so the recording rolls: it keeps the most recent samples
//     that fit (about 30 min of simulated time at Ts = 1 ms) and the CSV says from when.
#include "sim/Scenario.h"

#include <QString>

#include <cstdint>
#include <optional>

namespace hsmc::io {

class RunBudget {
public:
    static constexpr std::uint64_t kCliSamples = 10'000'000;
    static constexpr qint64 kCliBytes = qint64{2} << 30;
    static constexpr std::uint64_t kExportSamples = 10'000'000;
    // 1.25 GiB: 30 min at Ts = 1 ms of the 720-byte sample pairs of kMaxSubsystems = 4.
    static constexpr qint64 kRecordingBytes = qint64{5} << 28;

    std::uint64_t maxSamples = kCliSamples;  ///< rows per controller
    qint64 maxBytes = kCliBytes;             ///< bytes of the output; 0: no byte budget
    QString samplesHint;                     ///< how to raise it, e.g. "raise it with --max-samples"
    QString bytesHint;

    /// hsmc-cli run's trace.
    [[nodiscard]] static RunBudget cliTrace();
    /// hsmc-lab --export (samples only: the image is small, the run is what costs).
    [[nodiscard]] static RunBudget dashboardExport();

    /// Rows a run of s writes per controller: t = 0, Ts, …, duration (core::Simulator::run), as
    /// a double so that a duration of 1e300 s does not overflow.
    [[nodiscard]] static double samplesOf(const core::Scenario& s);

    /// Why s does not fit this budget, or nullopt. bytesPerRowAtLeast is the fewest bytes a row
    /// can take (e.g. "0," per column); a run that must pass maxBytes even then is refused now.
    [[nodiscard]] std::optional<QString> check(const core::Scenario& s, int bytesPerRowAtLeast = 0) const;
};

}  // namespace hsmc::io
