// SPDX-License-Identifier: MIT
#include "sim/RealtimePacer.h"

#include <algorithm>
#include <cmath>

namespace hsmc::core {

RealtimePacer::Nanos RealtimePacer::steadyNow()
{
    return std::chrono::duration_cast<Nanos>(std::chrono::steady_clock::now().time_since_epoch());
}

RealtimePacer::RealtimePacer(Clock clock, Nanos maxLag, Nanos meterWindow)
    : clock_(std::move(clock)), maxLag_(maxLag), meterWindow_(meterWindow)
{
}

void RealtimePacer::setRate(double rate)
{
    if (!std::isfinite(rate)) return;
    rate_ = rate <= 0.0 ? 0.0 : std::clamp(rate, kMinRate, kMaxRate);
    resync();
}

void RealtimePacer::resync()
{
    anchored_ = false;
}

RealtimePacer::Nanos RealtimePacer::wait(double t)
{
    if (rate_ == 0.0) return Nanos::zero();
    const Nanos now = clock_();
    if (!anchored_) {
        anchored_ = true;
        wall0_ = now;
        sim0_ = t;
        return Nanos::zero();
    }
    const auto offset = std::chrono::duration<double>((t - sim0_) / rate_);
    const Nanos due = wall0_ + std::chrono::round<Nanos>(offset);
    if (now - due > maxLag_) {
        // A stall: start counting again from here rather than racing through the backlog.
        ++stallResyncs_;
        wall0_ = now;
        sim0_ = t;
        return Nanos::zero();
    }
    return due > now ? due - now : Nanos::zero();
}

void RealtimePacer::record(double t)
{
    const Nanos now = clock_();
    if (!metering_) {
        metering_ = true;
        meterWall_ = now;
        meterSim_ = t;
        return;
    }
    const Nanos elapsed = now - meterWall_;
    if (elapsed >= meterWindow_) {
        factor_ = (t - meterSim_) / std::chrono::duration<double>(elapsed).count();
        meterWall_ = now;
        meterSim_ = t;
    }
}

void RealtimePacer::resetMeter()
{
    metering_ = false;
    factor_ = 0.0;
}

}  // namespace hsmc::core
