// SPDX-License-Identifier: MIT
#include "io/FuzzyText.h"

#include <charconv>
#include <cmath>

namespace hsmc::core {

std::string FuzzyText::number(long double v)
{
    if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
    char buf[64];
    const auto d = static_cast<double>(v);
    std::to_chars_result r;
    if (static_cast<long double>(d) == v)
        r = std::to_chars(buf, buf + sizeof buf, d);  // shortest round trip
    else
        r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 21);
    return r.ec == std::errc{} ? std::string(buf, r.ptr) : std::string("nan");
}

std::optional<long double> FuzzyText::parse(std::string_view t)
{
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // from_chars takes no '+'
    if (t.empty()) return std::nullopt;
    // libstdc++ 12 reads a long double through strtold, which runs strlen over the text: past the
    // end of a view into a bigger buffer. A terminated copy keeps it inside (found by fuzzing).
    const std::string own(t);
    long double v = 0.0L;
    const auto [ptr, ec] = std::from_chars(own.data(), own.data() + own.size(), v);
    if (ec != std::errc{} || ptr != own.data() + own.size() || std::isnan(v)) return std::nullopt;
    // Rounding the text to long double and that to double can land on the other side of a
    // midpoint between two doubles (double rounding). A nudge by a long double ulp or two
    // towards the double nearest the text makes both readings agree: (double)v is exactly what
    // the text says as a double, and v stays within 2 ulp of the text.
    double d = 0.0;
    const auto [dptr, dec] = std::from_chars(t.data(), t.data() + t.size(), d);
    for (int i = 0; i < 3 && dec == std::errc{} && std::isfinite(d) && static_cast<double>(v) != d; ++i)
        v = std::nextafter(v, static_cast<long double>(d));
    return v;
}

std::vector<std::string_view> FuzzyText::lines(std::string_view text)
{
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<std::string_view> out;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        out.push_back(line);
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return out;
}

std::string_view FuzzyText::trim(std::string_view t)
{
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    while (!t.empty() && blank(t.front())) t.remove_prefix(1);
    while (!t.empty() && blank(t.back())) t.remove_suffix(1);
    return t;
}

std::vector<std::string_view> FuzzyText::words(std::string_view t, bool commas)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    const auto sep = [&](char c) { return c == ' ' || c == '\t' || (commas && c == ','); };
    while (i < t.size()) {
        while (i < t.size() && sep(t[i])) ++i;
        const std::size_t start = i;
        while (i < t.size() && !sep(t[i])) ++i;
        if (i > start) out.push_back(t.substr(start, i - start));
    }
    return out;
}

}  // namespace hsmc::core
