// SPDX-License-Identifier: MIT
#include "io/ParseList.h"

#include <charconv>
#include <cmath>

namespace hsmc::core {

namespace {
std::vector<std::string_view> items(std::string_view text)
{
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        out.push_back(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return out;
}
std::string quoted(std::string_view s)
{
    return "'" + std::string(s.substr(0, 40)) + (s.size() > 40 ? "…'" : "'");
}
}  // namespace

std::optional<std::vector<double>> parseNumberList(std::string_view text, std::string& error)
{
    std::vector<double> values;
    const auto parts = items(text);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto v = parseNumber(parts[i]);
        if (!v) {
            error = "item " + std::to_string(i + 1) + " " + quoted(parts[i]) + " is not a finite number";
            return std::nullopt;
        }
        values.push_back(*v);
    }
    return values;
}

std::optional<std::vector<std::pair<std::string, double>>> parseAssignments(std::string_view text, std::string& error)
{
    std::vector<std::pair<std::string, double>> out;
    const auto parts = items(text);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto part = parts[i];
        const auto eq = part.find('=');
        if (eq == std::string_view::npos || eq == 0) {
            error = "item " + std::to_string(i + 1) + " " + quoted(part) + " is not name=value";
            return std::nullopt;
        }
        const auto name = part.substr(0, eq);
        bool ok = !(name[0] >= '0' && name[0] <= '9');
        for (char ch : name)
            ok = ok && ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_');
        if (!ok) {
            error = "item " + std::to_string(i + 1) + ": " + quoted(name) + " is not a parameter name";
            return std::nullopt;
        }
        const auto v = parseNumber(part.substr(eq + 1));
        if (!v) {
            error = "item " + std::to_string(i + 1) + ": the value of " + std::string(name) + " " +
                    quoted(part.substr(eq + 1)) + " is not a finite number";
            return std::nullopt;
        }
        out.emplace_back(std::string(name), *v);
    }
    return out;
}

}  // namespace hsmc::core
