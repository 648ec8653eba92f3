// SPDX-License-Identifier: MIT
#include "sim/StopText.h"

#include "model/Format.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace hsmc::core::detail {

namespace {
// Six significant digits: enough to tell a value from the bound it just passed.
std::string short6(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// "1.62 rad (92.8°)": an angle for people.
std::string angleText(double rad)
{
    return short6(rad) + " rad (" + num(std::round(rad * 1800.0 / std::numbers::pi) / 10.0) + "°)";
}
}  // namespace

std::string timeText(double t)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", t);
    return buf;
}

std::string divergedText(std::string_view who, double t, int j, double value, double limit)
{
    return std::string(who) + " diverged at t = " + timeText(t) + " s: x" + num(j + 1) + " = " + num(value) +
           " (limit ±" + num(limit) + ")";
}

std::string fellText(std::string_view who, double t, const EnvelopeLimit& limit, const State& x, int states,
                     double angleLimit, double trackLimit)
{
    double q = 0.0;
    for (int j = 0; j < states; ++j) q += limit.weights[j] * x[j];
    const std::string what = std::string(limit.name) + " at ";
    const std::string fell = std::string(who) + ": the plant fell at t = " + timeText(t) + " s: ";
    if (limit.kind == EnvelopeKind::Angle)
        return fell + what + angleText(q) + " from upright, past ±" + angleText(angleLimit) + " (angle_limit)";
    return fell + what + short6(q) + " m, past ±" + short6(trackLimit) + " m of track (track_limit)";
}

std::string singularText(std::string_view who, double t, double denominator, double threshold)
{
    return std::string(who) + " law is singular at t = " + timeText(t) +
           " s: |Σ αᵢ bᵢ| = " + num(std::abs(denominator)) + " is below " + num(threshold) +
           " (change lambda or the plant)";
}

std::string nonFiniteText(std::string_view who, double t)
{
    return std::string(who) + " produced a non-finite u at t = " + timeText(t) + " s";
}

}  // namespace hsmc::core::detail
