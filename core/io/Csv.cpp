// SPDX-License-Identifier: MIT
#include "io/Csv.h"

#include "model/Format.h"

#include <algorithm>
#include <charconv>

namespace hsmc::core {

namespace {
std::vector<std::string_view> split(std::string_view line)
{
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return cells;
}
}  // namespace

std::optional<CsvTable> readCsv(std::istream& in, std::string& error, const std::vector<std::string>& textColumns,
                                std::size_t maxRows)
{
    CsvTable table;
    std::string line;
    std::size_t lineNo = 0;
    bool haveHeader = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line.front() == '#') continue;
        const auto cells = split(line);
        if (!haveHeader) {
            for (auto c : cells) {
                if (c.empty()) {
                    error = "line " + std::to_string(lineNo) + ": empty column name in the header";
                    return std::nullopt;
                }
                table.header.emplace_back(c);
                table.isText.push_back(std::find(textColumns.begin(), textColumns.end(), c) != textColumns.end());
            }
            haveHeader = true;
            continue;
        }
        if (cells.size() != table.header.size()) {
            error = "line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                    std::to_string(table.header.size());
            return std::nullopt;
        }
        if (table.rows.size() >= maxRows) {
            error = "line " + std::to_string(lineNo) + ": more than " + std::to_string(maxRows) + " rows";
            return std::nullopt;
        }
        std::vector<double> values;
        std::vector<std::string> texts;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (table.isText[i]) {
                texts.emplace_back(cells[i]);
                continue;
            }
            double v = 0.0;
            const auto cell = cells[i];
            auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
            if (cell.empty() || ec != std::errc{} || ptr != cell.data() + cell.size()) {
                error = "line " + std::to_string(lineNo) + ": column '" + table.header[i] + "' is not a number: '" +
                        std::string(cell.substr(0, 40)) + "'";
                return std::nullopt;
            }
            values.push_back(v);
        }
        table.rows.push_back(std::move(values));
        table.text.push_back(std::move(texts));
    }
    if (!haveHeader) {
        error = "no header row";
        return std::nullopt;
    }
    return table;
}

}  // namespace hsmc::core
