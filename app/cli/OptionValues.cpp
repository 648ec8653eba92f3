// SPDX-License-Identifier: MIT
#include "OptionValues.h"

#include "io/ParseList.h"

#include <charconv>
#include <limits>

namespace hsmc::app {

namespace {
// The text as ASCII bytes; nullopt when it holds anything else (a digit in another script is
// not a digit here).
std::optional<QByteArray> ascii(const QString& text)
{
    for (const QChar c : text)
        if (c.unicode() > 0x7F) return std::nullopt;
    return text.toLatin1();
}
}  // namespace

std::optional<double> OptionValues::number(const QString& text)
{
    const auto a = ascii(text);
    if (!a) return std::nullopt;
    return core::parseNumber(std::string_view(a->constData(), static_cast<std::size_t>(a->size())));
}

std::optional<std::uint64_t> OptionValues::unsignedWhole(const QString& text)
{
    const auto a = ascii(text);
    if (!a || a->isEmpty()) return std::nullopt;
    std::uint64_t v = 0;
    const char* end = a->constData() + a->size();
    const auto [ptr, ec] = std::from_chars(a->constData(), end, v);  // no sign, no spaces
    if (ec != std::errc{} || ptr != end) return std::nullopt;
    return v;
}

std::optional<long long> OptionValues::whole(const QString& text, long long lo, long long hi)
{
    const auto a = ascii(text);
    if (!a || a->isEmpty() || (a->front() == '-' && lo >= 0)) return std::nullopt;
    long long v = 0;
    const char* end = a->constData() + a->size();
    const auto [ptr, ec] = std::from_chars(a->constData(), end, v);
    if (ec != std::errc{} || ptr != end || v < lo || v > hi) return std::nullopt;
    return v;
}

std::optional<std::int64_t> OptionValues::bytes(const QString& text)
{
    QString digits = text;
    int shift = 0;
    if (!digits.isEmpty()) {
        const QChar last = digits.back().toUpper();
        const int s = last == u'K' ? 10 : last == u'M' ? 20 : last == u'G' ? 30 : last == u'T' ? 40 : 0;
        if (s > 0) {
            shift = s;
            digits.chop(1);
        }
    }
    const auto v = unsignedWhole(digits);
    if (!v || *v == 0) return std::nullopt;
    const std::uint64_t max = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) >> shift;
    if (*v > max) return std::nullopt;
    return static_cast<std::int64_t>(*v << shift);
}

}  // namespace hsmc::app
