// SPDX-License-Identifier: MIT
#pragma once
// Trace CSV files read back in the tests: the whole table, and where a numeric column is in its rows.
#include "io/Csv.h"

#include <QString>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace hsmc::test {

/// The table in path (text columns as named), or nullopt with *error set.
inline std::optional<core::CsvTable> readCsvFile(const QString& path, std::string& error,
                                                 const std::vector<std::string>& textColumns = {})
{
    std::ifstream in(path.toStdString());
    if (!in) {
        error = "cannot open " + path.toStdString();
        return std::nullopt;
    }
    return core::readCsv(in, error, textColumns);
}

/// The same for a test that cannot go on without it: a file that does not parse ends the test run.
inline core::CsvTable readTable(const QString& path, const std::vector<std::string>& textColumns = {})
{
    std::string error;
    auto t = readCsvFile(path, error, textColumns);
    if (!t) {
        std::fprintf(stderr, "CSV did not parse: %s\n", error.c_str());
        std::abort();
    }
    return *t;
}

/// Where column `name` is in the table's rows (which hold the numeric columns only), or −1.
inline int numericColumn(const core::CsvTable& t, const std::string& name)
{
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end()) return -1;
    const auto at = static_cast<std::size_t>(it - t.header.begin());
    if (at < t.isText.size() && t.isText[at]) return -1;
    int numeric = 0;
    for (std::size_t i = 0; i < at; ++i) numeric += i < t.isText.size() && t.isText[i] ? 0 : 1;
    return numeric;
}

}  // namespace hsmc::test
