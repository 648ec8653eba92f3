// SPDX-License-Identifier: MIT
#include "StudyJob.h"

#include <QThread>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

namespace hsmc::ui {

StudyJob::StudyJob(QObject* parent) : QObject(parent), timer_(new QTimer(this))
{
    timer_->setInterval(33);
    connect(timer_, &QTimer::timeout, this, &StudyJob::drain);
}

StudyJob::~StudyJob()
{
    stopThread();
}

void StudyJob::setDrainInterval(int ms)
{
    timer_->setInterval(std::max(ms, 33));  // never more than 30 batches a second
}

void StudyJob::start(const core::StudySpec& spec, std::vector<std::size_t> order, int threads)
{
    if (thread_) {
        stopThread();
        emit finished(true);
    }
    cancel_ = false;
    workerDone_ = false;
    {
        const std::lock_guard lock(inboxMutex_);
        inbox_.clear();
    }
    done_ = 0;
    total_ = order.size();
    // By default one core stays with the lab — except for the first sixteenth of the cells (a
    // 64 × 64 grid's coarse 16 × 16 picture, under a second of CPU), which gets every core: on two
    // cores one worker alone would take twice as long to show the first whole map.
    const int cores = std::max(1, QThread::idealThreadCount());
    const bool byDefault = threads <= 0;
    if (byDefault) threads = std::max(1, cores - 1);
    const std::size_t head = byDefault && cores > threads ? (order.size() + 15) / 16 : 0;
    // The thread owns copies: the window may edit its form (and its spec) while the study runs.
    thread_ = QThread::create([this, spec, order = std::move(order), threads, cores, head] {
        core::StudyRunOptions options;
        options.cancel = &cancel_;
        options.progress = [this](std::size_t, std::size_t, const core::CellResult& cell) {
            const std::lock_guard lock(inboxMutex_);
            inbox_.push_back(cell);
        };
        // The results come through progress.
        const std::span<const std::size_t> cells(order);
        if (head > 0) {
            options.threads = cores;
            (void)core::runCells(spec, cells.first(head), options);
        }
        options.threads = threads;
        if (!cancel_ && head < cells.size()) (void)core::runCells(spec, cells.subspan(head), options);
        workerDone_ = true;
    });
    thread_->start(QThread::LowPriority);
    clock_.start();
    timer_->start();
}

void StudyJob::cancel()
{
    cancel_ = true;
}

void StudyJob::drain()
{
    std::vector<core::CellResult> batch;
    {
        const std::lock_guard lock(inboxMutex_);
        batch.swap(inbox_);
    }
    // Read after the inbox: a worker that is done has delivered everything before setting it.
    const bool workerDone = workerDone_;
    if (!batch.empty()) {
        done_ += batch.size();
        emit results(batch);
        const double elapsed = static_cast<double>(clock_.elapsed()) * 1e-3;
        const double eta = done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_)
                                     : std::numeric_limits<double>::quiet_NaN();
        emit progress(done_, total_, eta);
    }
    if (workerDone) {
        const std::lock_guard lock(inboxMutex_);
        if (!inbox_.empty()) return;  // cannot happen once workerDone is set, but never drop a cell
    } else {
        return;
    }
    const bool cancelled = cancel_ || done_ < total_;
    stopThread();
    emit finished(cancelled);
}

void StudyJob::stopThread()
{
    timer_->stop();
    if (!thread_) return;
    cancel_ = true;
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
}

}  // namespace hsmc::ui
