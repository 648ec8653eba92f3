// SPDX-License-Identifier: MIT
#pragma once
// StudyJob: one robustness study running off the GUI thread, its results delivered to the GUI
// thread in batches.
//
// Thread use: start(), cancel() and every signal belong to the GUI thread (the object's thread).
// The cells run in core::runCells on a QThread of the job's own (which spreads them over worker
// threads); each finished cell is put in a mutex-guarded inbox by core's progress callback, and a
// QTimer on the GUI thread empties the inbox at most every drainMs (≤ 30 Hz), so a study of 65 536
// fast cells costs the GUI a few dozen batches a second, never one signal (and one repaint) per
// cell. cancel() only sets an atomic the runner reads between cells and every 1024 samples.
#include "study/StudyRunner.h"

#include <QElapsedTimer>
#include <QObject>

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

class QThread;
class QTimer;

namespace hsmc::ui {

class StudyJob : public QObject {
    Q_OBJECT
public:
    explicit StudyJob(QObject* parent = nullptr);
    ~StudyJob() override;  ///< cancels a running study and waits for its threads

    /// Runs the cells of spec in `order` (e.g. core::coarseToFine) on `threads` workers (0: one
    /// core is left to the lab's live simulation and the GUI, after the first sixteenth of the
    /// cells, which runs on every core so the first coarse map comes soon). A study already
    /// running is cancelled first.
    void start(const core::StudySpec& spec, std::vector<std::size_t> order, int threads = 0);
    /// Asks the study to stop; finished(true) follows once the threads are done.
    void cancel();
    [[nodiscard]] bool running() const { return thread_ != nullptr; }
    /// The GUI-side delivery interval, ms (default 33: 30 batches a second at most).
    void setDrainInterval(int ms);
    [[nodiscard]] std::size_t done() const { return done_; }
    [[nodiscard]] std::size_t total() const { return total_; }

signals:
    /// Cells finished since the last batch (completion order).
    void results(const std::vector<hsmc::core::CellResult>& batch);
    /// After each batch: cells done of total, and the estimated seconds left (NaN: not known yet).
    void progress(std::size_t done, std::size_t total, double etaSeconds);
    /// The study ended: every cell ran (cancelled = false) or cancel() stopped it.
    void finished(bool cancelled);

private:
    void drain();
    void stopThread();

    QThread* thread_ = nullptr;
    QTimer* timer_ = nullptr;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> workerDone_{false};
    std::mutex inboxMutex_;
    std::vector<core::CellResult> inbox_;  // guarded by inboxMutex_
    std::size_t done_ = 0;
    std::size_t total_ = 0;
    QElapsedTimer clock_;
};

}  // namespace hsmc::ui
