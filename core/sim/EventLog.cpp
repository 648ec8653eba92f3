// SPDX-License-Identifier: MIT
#include "sim/EventLog.h"

#include "model/Format.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace hsmc::core {

namespace {

std::string u64(std::uint64_t v)
{
    return std::to_string(v);
}

bool fail(std::string* why, std::string text)
{
    if (why) *why = std::move(text);
    return false;
}

// Whole-string numbers only: "1e-3" yes, " 1", "1x", "nan" no.
bool parseDouble(std::string_view s, double& out)
{
    if (s.empty() || s.front() == '+') return false;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && ptr == s.data() + s.size() && std::isfinite(out);
}

template <typename Int>
bool parseInt(std::string_view s, Int& out)
{
    if (s.empty()) return false;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && ptr == s.data() + s.size();
}

std::vector<std::string_view> words(std::string_view line)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ') ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool validName(std::string_view s)
{
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    });
}

bool validValue(std::string_view s)
{
    return !s.empty() && s.find_first_of(" =,\t\r\n") == std::string_view::npos;
}

}  // namespace

std::string toText(const Event& e)
{
    std::string t = "@" + u64(e.sample);
    if (e.kind == EventKind::Edit) {
        t += " edit lanes=" + u64(e.lanes);
        for (const Assignment& a : e.changes) t += " " + a.name + "=" + a.value;
    } else {
        t += " kick joint=" + num(e.joint) + " size=" + num(e.size) + " duration=" + num(e.duration);
    }
    return t;
}

std::optional<Event> parseEvent(std::string_view line, std::string* why)
{
    const auto w = words(line);
    Event e;
    if (w.size() < 2 || w[0].size() < 2 || w[0][0] != '@' || !parseInt(w[0].substr(1), e.sample)) {
        fail(why, "an event starts with @<sample index> and a kind (edit or kick)");
        return std::nullopt;
    }
    auto pair = [&](std::string_view word, std::string_view& name, std::string_view& value) {
        const std::size_t eq = word.find('=');
        if (eq == std::string_view::npos) return false;
        name = word.substr(0, eq);
        value = word.substr(eq + 1);
        return validName(name) && validValue(value);
    };
    std::string_view name, value;
    if (w[1] == "edit") {
        e.kind = EventKind::Edit;
        if (w.size() < 3 || !pair(w[2], name, value) || name != "lanes" || !parseInt(value, e.lanes)) {
            fail(why, "@" + u64(e.sample) + " edit: lanes=<mask> must follow 'edit'");
            return std::nullopt;
        }
        if (w.size() < 4) {
            fail(why, "@" + u64(e.sample) + " edit: no name=value change");
            return std::nullopt;
        }
        for (std::size_t i = 3; i < w.size(); ++i) {
            if (!pair(w[i], name, value)) {
                fail(why, "@" + u64(e.sample) + " edit: '" + std::string(w[i]) + "' is not name=value");
                return std::nullopt;
            }
            e.changes.push_back({std::string(name), std::string(value)});
        }
        return e;
    }
    if (w[1] == "kick") {
        e.kind = EventKind::Kick;
        bool haveJoint = false, haveSize = false, haveDuration = false;
        for (std::size_t i = 2; i < w.size(); ++i) {
            bool ok = pair(w[i], name, value);
            if (ok && name == "joint" && !haveJoint)
                ok = haveJoint = parseInt(value, e.joint) && e.joint >= 0;
            else if (ok && name == "size" && !haveSize)
                ok = haveSize = parseDouble(value, e.size);
            else if (ok && name == "duration" && !haveDuration)
                ok = haveDuration = parseDouble(value, e.duration) && e.duration > 0.0;
            else
                ok = false;
            if (!ok) {
                fail(why, "@" + u64(e.sample) + " kick: '" + std::string(w[i]) +
                              "' is not joint=<j ≥ 0>, size=<number> or duration=<seconds > 0> (each once)");
                return std::nullopt;
            }
        }
        if (!haveJoint || !haveSize || !haveDuration) {
            fail(why, "@" + u64(e.sample) + " kick: needs joint=, size= and duration=");
            return std::nullopt;
        }
        return e;
    }
    fail(why, "@" + u64(e.sample) + ": unknown event kind '" + std::string(w[1]) + "' (edit or kick)");
    return std::nullopt;
}

void EventLog::add(Event e)
{
    const auto pos = std::upper_bound(events_.begin(), events_.end(), e.sample,
                                      [](std::uint64_t k, const Event& x) { return k < x.sample; });
    events_.insert(pos, std::move(e));
}

std::pair<std::size_t, std::size_t> EventLog::at(std::uint64_t k) const
{
    const auto lo = std::lower_bound(events_.begin(), events_.end(), k,
                                     [](const Event& x, std::uint64_t s) { return x.sample < s; });
    const auto hi =
        std::upper_bound(lo, events_.end(), k, [](std::uint64_t s, const Event& x) { return s < x.sample; });
    return {static_cast<std::size_t>(lo - events_.begin()), static_cast<std::size_t>(hi - events_.begin())};
}

EventLog EventLog::before(std::uint64_t k) const
{
    EventLog out;
    for (const Event& e : events_)
        if (e.sample < k) out.events_.push_back(e);
    return out;
}

}  // namespace hsmc::core
