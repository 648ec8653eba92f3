// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli study`'s progress on standard error: cells done/total, the rate and the time left.
// On a terminal one line rewritten in place (at most 10 times a second); otherwise (a log, a
// pipe) a plain line at most once a second and at the end. Called from the runner's worker
// threads one call at a time (StudyRunner.h), so it needs no lock.
#include <QElapsedTimer>

#include <cstddef>

namespace hsmc::app {

class StudyProgress {
public:
    /// total: the study's cells; already: those done before this run (resumed).
    StudyProgress(std::size_t total, std::size_t already);
    /// doneNow: cells finished by this run so far.
    void update(std::size_t doneNow);
    /// Ends the updating line (a newline on a terminal).
    void finish();

private:
    void print(std::size_t doneNow);

    std::size_t total_;
    std::size_t already_;
    bool terminal_;
    bool printed_ = false;
    QElapsedTimer clock_;
    qint64 lastPrint_ = -1'000'000;
    std::size_t lastDone_ = 0;
};

}  // namespace hsmc::app
