#pragma once
// RunRecorder: the current run, recorded for "File ▸ Export run to CSV…" with bounded memory.
//
// The lab window hands it every SamplePair it drains from the bridge (add) and calls flush()
// once per frame: the pairs are appended in one write to a QTemporaryFile as raw core::Sample
// records (HRSMC then HRFSMC), so memory stays at one frame's batch however long the run. The
// recording keeps the first kMaxSeconds of simulated time, at most kMaxSamples samples per
// controller (30 min at Ts = 1 ms is 1.8 million; the temporary file then holds about
// 2 × 1.8 M × sizeof(core::Sample) bytes); after that capped() is true and later samples are
// dropped. start() — on load and reset — begins a new recording from the scenario as it is then;
// edits applied during the run are kept with their times (addEdit) and listed in the CSV's
// comment header, so a reader knows the preset there is the starting point.
//
// GUI thread only.
#include "bridge/SimulationBridge.h"
#include "io/Preset.h"
#include "sim/Scenario.h"

#include <QByteArray>
#include <QString>
#include <QTemporaryFile>

#include <cstddef>
#include <memory>
#include <vector>

namespace hsmc::ui {

class RunRecorder {
public:
    static constexpr double kMaxSeconds = 1800.0;          ///< the first 30 min of simulated time
    static constexpr std::size_t kMaxSamples = 2'000'000;  ///< per controller (Ts < 0.9 ms hits this first)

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
    /// Writes the buffered pairs to the temporary file (one write).
    void flush();
    void addEdit(double t, const QString& what);

    [[nodiscard]] std::size_t count() const { return count_; }  ///< pairs recorded
    [[nodiscard]] bool capped() const { return capped_; }
    [[nodiscard]] double lastTime() const { return lastT_; }
    [[nodiscard]] const core::Scenario& scenario() const { return scenario_; }
    [[nodiscard]] const std::vector<Edit>& edits() const { return edits_; }
    /// Set when the temporary file could not be created or written (the recording stops).
    [[nodiscard]] const QString& error() const { return error_; }

    /// Writes the recording as a trace CSV (io::TraceCsvWriter format) to path through QSaveFile,
    /// with the edits and the cap in extra comment lines. False with *error (naming the path and
    /// the reason) on failure; an old file at path is then left as it was.
    bool exportCsv(const QString& path, const io::PresetInfo& info, QString* error);

private:
    std::unique_ptr<QTemporaryFile> file_;
    QByteArray batch_;
    core::Scenario scenario_;
    std::vector<Edit> edits_;
    std::size_t count_ = 0;
    double lastT_ = 0.0;
    bool capped_ = false;
    QString error_;
};

}  // namespace hsmc::ui
