// SPDX-License-Identifier: MIT
#include "io/Csv.h"

#include "model/Format.h"

#include <algorithm>
#include <charconv>

namespace hsmc::core {

std::vector<std::string> CsvWriter::columns(int n)
{
    std::vector<std::string> c{"t"};
    for (int j = 1; j <= 2 * n; ++j) c.push_back("x" + num(j));
    c.emplace_back("u");
    for (int i = 1; i <= n; ++i) c.push_back("s" + num(i));
    c.emplace_back("Sn");
    for (int i = 1; i < n; ++i) c.push_back("S" + num(i));
    for (const char* name : {"eta", "u_eq", "u_reach", "u_switch", "u_mismatch"}) c.emplace_back(name);
    for (int i = 1; i <= n; ++i) c.push_back("d" + num(i));
    return c;
}

CsvWriter::CsvWriter(std::ostream& out, int n, std::vector<std::string> leadingColumns)
    : out_(out), n_(n), leading_(std::move(leadingColumns))
{
    line_.reserve(1024);
}

void CsvWriter::writeHeader()
{
    std::string h;
    for (const auto& c : leading_) h += c + ",";
    const auto cols = columns(n_);
    for (std::size_t i = 0; i < cols.size(); ++i) h += (i ? "," : "") + cols[i];
    out_ << h << '\n';
}

void CsvWriter::writeRow(const Sample& s, std::span<const std::string> leading)
{
    line_.clear();
    for (const auto& text : leading) {
        line_ += text;
        line_ += ',';
    }
    char buf[32];
    auto put = [&](double v) {
        auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
        line_.append(buf, ec == std::errc{} ? ptr : buf);
        line_ += ',';
    };
    const auto& c = s.control;
    put(s.t);
    for (int j = 0; j < 2 * n_; ++j) put(s.x[j]);
    put(c.u);
    for (int i = 0; i < n_; ++i) put(c.surfaces.s[i]);
    put(c.surfaces.Sn);
    for (int i = 0; i + 1 < n_; ++i) put(c.surfaces.layers[i]);
    put(c.eta);
    put(c.uEquivalent);
    put(c.uReaching);
    put(c.uSwitching);
    put(c.uMismatch);
    for (int i = 0; i < n_; ++i) put(s.d[i]);
    line_.back() = '\n';
    out_ << line_;
}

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
