// SPDX-License-Identifier: MIT
#include "metrics/MetricsAccumulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsmc::core {

MetricsAccumulator::MetricsAccumulator(int states, double ts) : states_(states), ts_(ts)
{
    if (states < 1 || states > kMaxStates || !(ts > 0.0)) throw std::invalid_argument("bad metrics set-up");
    window_.assign(static_cast<std::size_t>(std::ceil(1.0 / ts - 1e-9)), 0.0);
    windowX_.assign(window_.size() * static_cast<std::size_t>(states), 0.0);
}

void MetricsAccumulator::reset()
{
    *this = MetricsAccumulator(states_, ts_);
}

void MetricsAccumulator::restartSpan()
{
    const State bands = peak_;
    *this = MetricsAccumulator(states_, ts_);
    peak_ = bands;
}

void MetricsAccumulator::add(const Sample& s)
{
    const double u = s.control.u;
    if (count_ == 0) {
        tFirst_ = s.t;
        x0_ = s.x;
    } else {
        // Rectangle rule on the ZOH grid: the sample's values hold until the next one.
        const double dt = s.t - tLast_;
        for (int j = 0; j < states_; ++j) iae_[j] += std::abs(lastX_[j]) * dt;
        integralU2_ += lastU_ * lastU_ * dt;
        variation_ += std::abs(u - lastU_);
    }
    for (int j = 0; j < states_; ++j) {
        const double a = std::abs(s.x[j]);
        // A new peak is itself outside its own 2 % band, so "last time outside" stays exact
        // although the band widens as the peak grows.
        if (a > peak_[j]) peak_[j] = a;
        if (a > 0.02 * peak_[j]) lastOutside_[j] = s.t;
        const double opposite = x0_[j] > 0.0 ? -s.x[j] : (x0_[j] < 0.0 ? s.x[j] : 0.0);
        overshoot_[j] = std::max(overshoot_[j], opposite);
    }
    peakU_ = std::max(peakU_, std::abs(u));
    window_[head_] = u;
    for (int j = 0; j < states_; ++j) windowX_[head_ * static_cast<std::size_t>(states_) + j] = s.x[j];
    head_ = (head_ + 1) % window_.size();
    filled_ = std::min(filled_ + 1, window_.size());
    lastU_ = u;
    lastX_ = s.x;
    tLast_ = s.t;
    ++count_;
}

Metrics MetricsAccumulator::result() const
{
    Metrics m;
    m.states = states_;
    m.duration = tLast_ - tFirst_;
    for (int j = 0; j < states_; ++j) {
        // Outside the band at the last row (or stopped early): it has not settled, whatever the
        // run's length says. Identically 0: settled from the first row.
        const bool settled = !stopped_ && count_ > 0 && (peak_[j] == 0.0 || lastOutside_[j] < tLast_);
        // (Never outside since a restartSpan(): settled from its first sample. A whole run's first
        // non-zero sample is always outside its own band, so there the max changes nothing.)
        m.settlingTime[j] = !settled         ? std::numeric_limits<double>::quiet_NaN()
                            : peak_[j] > 0.0 ? std::max(0.0, lastOutside_[j] - tFirst_)
                                             : 0.0;
        m.overshoot[j] = overshoot_[j];
        m.iae[j] = iae_[j];
    }
    m.peakAbsU = peakU_;
    m.integralU2 = integralU2_;
    m.chatteringIndex = m.duration > 0.0 ? variation_ / m.duration : 0.0;
    double sum2 = 0.0;
    int changes = 0;
    double prev = 0.0;
    const std::size_t start = (head_ + window_.size() - filled_) % window_.size();
    for (std::size_t i = 0; i < filled_; ++i) {
        const double u = window_[(start + i) % window_.size()];
        sum2 += u * u;
        if (i > 0 && ((u > 0.0 && prev < 0.0) || (u < 0.0 && prev > 0.0))) ++changes;
        if (u != 0.0) prev = u;
    }
    m.rmsULastSecond = filled_ > 0 ? std::sqrt(sum2 / static_cast<double>(filled_)) : 0.0;
    m.signChangesLastSecond = changes;
    for (int j = 0; j < states_; ++j) {
        double sumX2 = 0.0, prevX = 0.0;
        int changesX = 0;
        for (std::size_t i = 0; i < filled_; ++i) {
            const double x = windowX_[((start + i) % window_.size()) * static_cast<std::size_t>(states_) + j];
            sumX2 += x * x;
            if (i > 0 && ((x > 0.0 && prevX < 0.0) || (x < 0.0 && prevX > 0.0))) ++changesX;
            if (x != 0.0) prevX = x;
        }
        m.rmsXLastSecond[j] = filled_ > 0 ? std::sqrt(sumX2 / static_cast<double>(filled_)) : 0.0;
        m.signChangesXLastSecond[j] = changesX;
    }
    return m;
}

}  // namespace hsmc::core
