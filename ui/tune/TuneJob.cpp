// SPDX-License-Identifier: MIT
#include "TuneJob.h"

#include <QThread>
#include <QTimer>

#include <algorithm>
#include <utility>

namespace hsmc::ui {

TuneJob::TuneJob(QObject* parent) : QObject(parent), timer_(new QTimer(this))
{
    timer_->setInterval(33);  // never more than 30 batches a second
    connect(timer_, &QTimer::timeout, this, &TuneJob::drain);
}

TuneJob::~TuneJob()
{
    stopThread();
}

void TuneJob::start(core::TuneSetup setup)
{
    if (thread_) {
        stopThread();
        emit finished(true, {});
    }
    cancel_ = false;
    workerDone_ = false;
    {
        const std::lock_guard lock(inboxMutex_);
        inbox_.clear();
        done_ = 0;
        budget_ = setup.budget;
        best_ = 0.0;
        outcome_.reset();
    }
    result_.reset();
    reportedDone_ = 0;
    if (setup.threads <= 0) setup.threads = std::max(1, QThread::idealThreadCount() - 1);
    // The thread owns its copy of the setup: the window's form may change while it runs.
    thread_ = QThread::create([this, setup = std::move(setup)] {
        core::TuneHooks hooks;
        hooks.cancel = &cancel_;
        hooks.evaluated = [this](std::span<const core::TuneEvaluation> batch) {
            const std::lock_guard lock(inboxMutex_);
            inbox_.insert(inbox_.end(), batch.begin(), batch.end());
        };
        hooks.progress = [this](std::size_t done, std::size_t budget, double best) {
            const std::lock_guard lock(inboxMutex_);
            done_ = done;
            budget_ = budget;
            best_ = best;
        };
        auto outcome = core::tune(setup, hooks);
        {
            const std::lock_guard lock(inboxMutex_);
            outcome_ = std::move(outcome);
        }
        workerDone_ = true;
    });
    thread_->start(QThread::LowPriority);
    timer_->start();
}

void TuneJob::cancel()
{
    cancel_ = true;
}

void TuneJob::drain()
{
    // Read before the inbox: a worker that is done has delivered everything before setting it.
    const bool workerDone = workerDone_;
    std::vector<core::TuneEvaluation> batch;
    std::size_t done = 0, budget = 0;
    double best = 0.0;
    {
        const std::lock_guard lock(inboxMutex_);
        batch.swap(inbox_);
        done = done_;
        budget = budget_;
        best = best_;
    }
    if (!batch.empty()) emit evaluations(batch);
    // The worker reports a batch's evaluations, then its count: a drain may fall between the two,
    // so the count is sent whenever it moved, not only with a batch.
    if (!batch.empty() || done != reportedDone_) {
        reportedDone_ = done;
        emit progress(done, budget, best);
    }
    if (!workerDone) return;
    std::optional<std::variant<core::TuneResult, std::string>> outcome;
    {
        const std::lock_guard lock(inboxMutex_);
        outcome.swap(outcome_);
    }
    const bool cancelled = cancel_;
    stopThread();
    QString error;
    if (!outcome) {
        error = tr("The tuning stopped without a result.");
    } else if (auto* why = std::get_if<std::string>(&*outcome)) {
        error = QString::fromStdString(*why);
    } else {
        result_ = std::get<core::TuneResult>(std::move(*outcome));
    }
    emit finished(cancelled || (result_ && result_->cancelled), error);
}

void TuneJob::stopThread()
{
    timer_->stop();
    if (!thread_) return;
    cancel_ = true;
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
}

}  // namespace hsmc::ui
