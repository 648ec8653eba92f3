// SPDX-License-Identifier: MIT
#pragma once
// RealtimePacer: when the next control sample is due on the wall clock (MuJoCo `simulate`'s
// sync of simulation time to wall time). Qt-free and single-threaded: the simulation thread owns
// one; the clock is injectable so a test can drive it without waiting.
//
// The pacer keeps an anchor (wall w0, sim t0). The sample at sim time t is due at
// w0 + (t − t0) / rate. A small lag is caught up by stepping without waiting; a lag larger than
// maxLag (a stall: a debugger, a suspended laptop, a heavy frame) re-anchors at (now, t) instead,
// so the simulation never races through a backlog to "catch up".
#include <chrono>
#include <cstdint>
#include <functional>

namespace hsmc::core {

class RealtimePacer {
public:
    using Nanos = std::chrono::nanoseconds;
    /// A monotonic clock: the time since any fixed epoch.
    using Clock = std::function<Nanos()>;

    static constexpr double kMinRate = 0.1;
    static constexpr double kMaxRate = 10.0;

    /// The production clock: std::chrono::steady_clock.
    [[nodiscard]] static Nanos steadyNow();

    explicit RealtimePacer(Clock clock = &RealtimePacer::steadyNow, Nanos maxLag = std::chrono::milliseconds(100),
                           Nanos meterWindow = std::chrono::milliseconds(500));

    /// rate: simulated seconds per wall second, clamped to [kMinRate, kMaxRate]; 0 (or less) means
    /// as fast as possible. Re-anchors, so a rate change never causes a jump or a burst.
    void setRate(double rate);
    [[nodiscard]] double rate() const { return rate_; }
    [[nodiscard]] bool asFastAsPossible() const { return rate_ == 0.0; }

    /// Forget the anchor: the next sample is due at once (after a pause, reset, load or step).
    void resync();

    /// How long to wait before publishing the sample at sim time t (s); zero when it is due, and
    /// always zero at as-fast-as-possible. Anchors on the first call after resync(); when more
    /// than maxLag behind, re-anchors at (now, t) and returns zero.
    [[nodiscard]] Nanos wait(double t);

    /// Note that the sample at sim time t was produced, for the real-time factor.
    void record(double t);
    /// Simulated seconds per wall second over the last complete meter window (0 before one).
    [[nodiscard]] double realTimeFactor() const { return factor_; }
    /// Restart the meter (after a pause: paused wall time is not simulation time).
    void resetMeter();

    /// How many times a stall made the pacer re-anchor (diagnostics and tests).
    [[nodiscard]] std::uint64_t stallResyncs() const { return stallResyncs_; }

private:
    Clock clock_;
    Nanos maxLag_;
    Nanos meterWindow_;
    double rate_ = 1.0;

    bool anchored_ = false;
    Nanos wall0_{};
    double sim0_ = 0.0;
    std::uint64_t stallResyncs_ = 0;

    bool metering_ = false;
    Nanos meterWall_{};
    double meterSim_ = 0.0;
    double factor_ = 0.0;
};

}  // namespace hsmc::core
