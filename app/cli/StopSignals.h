// SPDX-License-Identifier: MIT
#pragma once
// SIGINT and SIGTERM turned into a cancel flag for as long as an object of this class lives: the
// handler only stores to a lock-free atomic (all a signal handler may safely do); the old
// handlers come back when it goes. One at a time (the flag is process-wide).
#include <atomic>
#include <csignal>

namespace hsmc::app {

class StopSignals {
public:
    StopSignals();  ///< clears the flag and installs the handlers
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    /// Set once SIGINT or SIGTERM arrived (or by anyone who wants the work to stop).
    [[nodiscard]] static std::atomic<bool>& flag();

private:
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
};

}  // namespace hsmc::app
