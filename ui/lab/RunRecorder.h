// SPDX-License-Identifier: MIT
#pragma once
// RunRecorder: the current run, recorded for "File ▸ Export run to CSV…" within a fixed budget.
//
// The lab window hands it every SamplePair it drains from the bridge (add) and calls flush()
// once per frame: the pairs are appended in one write to a QTemporaryFile as raw core::Sample
// records (HRSMC then HRFSMC), so memory stays at one frame's batch however long the run. The
// file holds at most io::RunBudget::kRecordingBytes (1.25 GiB): a live run may go on for ever, so
// the recording rolls — the file is a ring, and once it is full each new pair replaces the
// oldest. It keeps the most recent capacity() pairs (about 30 min of simulated time at
// Ts = 1 ms); rolled() says older ones were dropped, and the CSV then says from which time it
// starts. start() — on load and reset — begins a new recording from the scenario as it is then;
// edits applied during the run are kept with their times (addEdit, the first kMaxEdits) and
// listed in the CSV's comment header, so a reader knows the preset there is the starting point.
//
// GUI thread only.
#include "bridge/SimulationBridge.h"
#include "io/Preset.h"
#include "io/RunBudget.h"
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QString>
#include <QTemporaryFile>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace hsmc::ui {

class RunRecorder {
public:
    /// Bytes of one recorded pair (both controllers' samples).
    static constexpr std::size_t kPairBytes = 2 * sizeof(core::Sample);
    /// Pairs the budget holds.
    static constexpr std::size_t kCapacity = static_cast<std::size_t>(io::RunBudget::kRecordingBytes) / kPairBytes;
    /// Edits listed in the CSV at most (later ones are counted, not kept).
    static constexpr std::size_t kMaxEdits = 100'000;

    struct Edit {
        double t;      ///< simulated time the edit took effect, s
        QString what;  ///< e.g. "c1 = 5"
    };

    RunRecorder();
    ~RunRecorder();

    /// Drops the old recording and starts one for a run of s from t = 0.
    void start(const core::Scenario& s);
    /// One drained sample pair (buffered until flush()).
    void add(const SamplePair& p);
    /// Writes the buffered pairs to the temporary file (one or two writes).
    void flush();
    void addEdit(double t, const QString& what);
    /// The same edit as the worker applied it (an event of core's event log, stamped by its
    /// sample): the exported CSV's preset carries them, so loading it replays the run.
    void addEvent(const core::Event& event);
    [[nodiscard]] const core::EventLog& events() const { return events_; }

    /// Pairs the recording holds (the most recent ones), at most capacity().
    [[nodiscard]] std::size_t count() const
    {
        return static_cast<std::size_t>(std::min<std::uint64_t>(total_, capacity_));
    }
    /// Pairs seen since start().
    [[nodiscard]] std::uint64_t total() const { return total_; }
    [[nodiscard]] std::size_t capacity() const { return capacity_; }
    /// True once older pairs have been dropped to stay within the budget.
    [[nodiscard]] bool rolled() const { return total_ > capacity_; }
    /// Simulated time of the oldest pair held, and of the newest.
    [[nodiscard]] double firstTime() const { return firstT_; }
    [[nodiscard]] double lastTime() const { return lastT_; }
    [[nodiscard]] const core::Scenario& scenario() const { return scenario_; }
    [[nodiscard]] const std::vector<Edit>& edits() const { return edits_; }
    /// The recorded pair nearest to time t (of those held), into *out; false when nothing is held
    /// or the recording cannot be read. Flushes the pairs waiting first.
    bool pairAt(double t, SamplePair* out);
    /// True while every applied event of the run is kept (events() then replays the run exactly).
    [[nodiscard]] bool eventsComplete() const { return eventsDropped_ == 0; }

    /// Set when the temporary file could not be created or written (the recording stops).
    [[nodiscard]] const QString& error() const { return error_; }
    /// One line for a status bar tooltip: the budget and what is kept.
    [[nodiscard]] static QString budgetText();

    /// A smaller ring, for tests (takes effect at the next start()).
    void setCapacity(std::size_t pairs) { requestedCapacity_ = std::max<std::size_t>(1, pairs); }

    /// Writes the recording as a trace CSV (io::TraceCsvWriter format) to path through
    /// io::SafeFile, with the edits and the roll in extra comment lines. False with *error
    /// (naming the path and the reason) on failure; an old file at path is then left as it was.
    bool exportCsv(const QString& path, const io::PresetInfo& info, QString* error);

private:
    bool writeAt(std::uint64_t pair, const char* data, std::size_t pairs);
    void stop(const QString& why);

    std::unique_ptr<QTemporaryFile> file_;
    QByteArray batch_;
    std::uint64_t batchFirst_ = 0;  // pair index of batch_'s first pair
    core::Scenario scenario_;
    std::vector<Edit> edits_;
    core::EventLog events_;  // at most kMaxEdits; later ones counted in editsDropped_
    std::size_t editsDropped_ = 0;
    std::size_t eventsDropped_ = 0;  // events beyond kMaxEdits: the log no longer replays the run
    std::uint64_t total_ = 0;
    std::size_t capacity_ = kCapacity;
    std::size_t requestedCapacity_ = kCapacity;
    double firstT_ = 0.0;  // of the oldest pair held: read back from the ring after each flush
    double lastT_ = 0.0;
    QString error_;
};

}  // namespace hsmc::ui
