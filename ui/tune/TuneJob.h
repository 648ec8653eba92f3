// SPDX-License-Identifier: MIT
#pragma once
// TuneJob: one gain tuning (core::tune) running off the GUI thread, its evaluations delivered to
// the GUI thread in batches.
//
// Thread use: start(), cancel() and every signal belong to the GUI thread (the object's thread).
// The tuning runs on a QThread of the job's own (core spreads each evaluation batch over worker
// threads); each finished batch of evaluations is put in a mutex-guarded inbox by core's hook, and
// a QTimer on the GUI thread empties it at most every 33 ms (≤ 30 Hz), like the Robustness
// window's StudyJob. cancel() only sets the atomic the tuner reads between runs.
#include "tune/Tuner.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <vector>

class QThread;
class QTimer;

namespace hsmc::ui {

class TuneJob : public QObject {
    Q_OBJECT
public:
    explicit TuneJob(QObject* parent = nullptr);
    ~TuneJob() override;  ///< cancels a running tuning and waits for its thread

    /// Runs the tuning (a tuning already running is cancelled first). threads ≤ 0 in setup: one
    /// core is left to the lab's live simulation and the GUI.
    void start(core::TuneSetup setup);
    /// Asks the tuning to stop; finished(true, …) follows once its thread is done.
    void cancel();
    [[nodiscard]] bool running() const { return thread_ != nullptr; }
    /// The last tuning's result (nullopt while running or when it was refused).
    [[nodiscard]] const std::optional<core::TuneResult>& result() const { return result_; }

signals:
    /// Evaluations finished since the last batch, in order.
    void evaluations(const std::vector<hsmc::core::TuneEvaluation>& batch);
    /// After each batch: evaluations done of the budget, the best cost so far.
    void progress(std::size_t done, std::size_t budget, double best);
    /// The tuning ended: error is empty when it gave a result (cancelled: stopped early).
    void finished(bool cancelled, const QString& error);

private:
    void drain();
    void stopThread();

    QThread* thread_ = nullptr;
    QTimer* timer_ = nullptr;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> workerDone_{false};
    std::mutex inboxMutex_;
    // guarded by inboxMutex_:
    std::vector<core::TuneEvaluation> inbox_;
    std::size_t done_ = 0, budget_ = 0;
    double best_ = 0.0;
    std::optional<std::variant<core::TuneResult, std::string>> outcome_;
    // GUI thread:
    std::optional<core::TuneResult> result_;
    std::size_t reportedDone_ = 0;
};

}  // namespace hsmc::ui
