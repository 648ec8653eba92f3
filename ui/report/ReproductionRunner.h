// SPDX-License-Identifier: MIT
#pragma once
// Reproduces the paper in the background: runs the plan's cases, writes their traces, renders
// the figures and writes report.md / report.html into one folder —
//   <setting>/<plant>-<preset infix>-k1-<k1>.csv        every run's trace (ui/io trace CSV)
//   <setting>/figNN_<plant>_<quantity>_<series>.png/.svg the paper's Figures 7–13 and 15–23
//   claims.json                                         every claim's verdict per setting, seeds, grid
//   report.md, report.html                              how it ran, a verdict per claim, metrics, figures
// with <setting> = "default" or "paper-like". Every file goes through SafeFile (ui/io). Beside
// the runs that draw the figures, metrics-only runs judge every claim on the options' seeds and
// on the grid of mismatch term × S_scale (ClaimJudgement.h); they are cases like the others
// (a progress step each, cancelled the same way).
//
// Progress: progress(done, total, what) after each step (a case simulated, a trace written, a
// figure drawn, the report written); then exactly one finished(result) per start(): succeeded,
// cancelled (only when cancel() was called) or failed with a message naming the option or file.
// finished() is never emitted from inside start(), so a caller may connect after starting.
//
// Threads: create, start, cancel and destroy on the GUI thread (a QApplication must exist; the
// offscreen platform will do). The simulations (Qt-free, CaseRun) and the trace files run on
// worker std::threads; their results do not depend on the thread count, and their steps reach
// the GUI thread through a mutex-guarded queue drained every 20 ms. The figures are QwtPlot
// widgets, so they are rendered on the GUI thread, one figure per event-loop turn: the GUI stays
// responsive and a cancel takes effect within one figure. Signals are emitted on the GUI thread.
// The destructor cancels and waits for the workers.
#include "CaseRun.h"
#include "ReproduceOptions.h"
#include "ReproductionPlan.h"
#include "ReproductionResult.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace hsmc::report {

class ReproductionRunner : public QObject {
    Q_OBJECT
public:
    explicit ReproductionRunner(QObject* parent = nullptr);
    ~ReproductionRunner() override;

    /// Starts a reproduction; false, doing nothing, while one is running. Every outcome, even
    /// options refused at once, arrives through finished().
    bool start(const ReproduceOptions& options);
    /// Asks the running reproduction to stop: finished() follows with Cancelled within one
    /// figure (or a few hundred simulation steps); report.md is not written. No effect when idle.
    void cancel();
    [[nodiscard]] bool isRunning() const { return running_; }

signals:
    /// done of total steps finished; what = the step just finished, for a status line.
    void progress(int done, int total, const QString& what);
    void finished(const hsmc::report::ReproductionResult& result);

private:
    void prepare();          // GUI thread: folders, presets, then the worker
    void work();             // worker thread: simulations, traces
    void drainWorker();      // GUI thread, on a timer: the worker's steps, then its end
    void simulationsDone();  // GUI thread, after work() has been joined
    void nextFigure();       // GUI thread, one figure per call
    void writeReport();
    bool writeFile(const QString& relPath, const QByteArray& bytes);
    void step(const QString& what);
    void fail(ReproductionResult::Failure failure, const QString& message);
    void finish(ReproductionResult::Status status, const QString& message = {});

    ReproduceOptions options_;
    ExpandedPlan expanded_;  // the options' settings, their judging seeds and the grid
    std::unique_ptr<ReproductionPlan> plan_;
    std::vector<CaseRun> runs_;  // the worker's while it runs; the GUI thread's after join()
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
    int done_ = 0, total_ = 0;
    // Set by the worker, read after join().
    QStringList workerFiles_;
    QString workerError_;
    // The worker's finished steps, taken by drainWorker(); then the flag that it has ended.
    struct Step {
        int done;
        QString what;
    };
    std::mutex stepsMutex_;
    std::vector<Step> steps_;
    std::atomic<bool> workerFinished_{false};
    QTimer drainTimer_;
    static constexpr int kDrainIntervalMs = 20;
    // The figure loop's position: the next setting and figure to draw.
    std::size_t figureSetting_ = 0, figureIndex_ = 0;
    ReproductionResult result_;
};

}  // namespace hsmc::report
