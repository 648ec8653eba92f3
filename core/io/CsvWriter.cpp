// SPDX-License-Identifier: MIT
#include "io/CsvWriter.h"

#include "model/Format.h"

namespace hsmc::core {

std::vector<std::string> CsvWriter::columns(int n, bool truePlant)
{
    std::vector<std::string> c{"t"};
    for (int j = 1; j <= 2 * n; ++j) c.push_back("x" + num(j));
    c.emplace_back("u");
    for (int i = 1; i <= n; ++i) c.push_back("s" + num(i));
    c.emplace_back("Sn");
    for (int i = 1; i < n; ++i) c.push_back("S" + num(i));
    for (const char* name : {"eta", "u_eq", "u_reach", "u_switch", "u_mismatch"}) c.emplace_back(name);
    for (int i = 1; i <= n; ++i) c.push_back("d" + num(i));
    if (truePlant) {
        c.emplace_back("u_applied");
        for (int j = 1; j <= 2 * n; ++j) c.push_back("y" + num(j));
        c.emplace_back("d_eff");
        c.emplace_back("D");
    }
    return c;
}

CsvWriter::CsvWriter(std::ostream& out, int n, std::vector<std::string> leadingColumns, bool truePlant)
    : out_(out), n_(n), truePlant_(truePlant), leading_(std::move(leadingColumns))
{
    line_.reserve(1024);
}

void CsvWriter::writeHeader()
{
    std::string h;
    for (const auto& c : leading_) h += c + ",";
    const auto cols = columns(n_, truePlant_);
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
    if (truePlant_) {
        put(s.uApplied);
        for (int j = 0; j < 2 * n_; ++j) put(s.seen[j]);
        put(s.effectiveMismatch);
        put(s.control.lumpedBound);
    }
    line_.back() = '\n';
    out_ << line_;
}

}  // namespace hsmc::core
