// SPDX-License-Identifier: MIT
#include "StudyRunsCsv.h"

#include "sim/RunStatusWord.h"

#include <QList>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>

namespace hsmc::io {

namespace {

constexpr int kLaneColumns = 8;

std::optional<double> readNumber(const QByteArray& text)
{
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    double v = 0.0;
    const char* end = text.constData() + text.size();
    const auto [ptr, ec] = std::from_chars(text.constData(), end, v);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return v;
}

}  // namespace

std::string StudyRunsCsv::number(double v)
{
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::array<char, 32> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return ec == std::errc() ? std::string(buf.data(), ptr) : std::string("nan");
}

std::vector<std::string> StudyRunsCsv::lanePrefixes(const core::StudySpec& s)
{
    std::vector<std::string> ids;
    std::set<std::string> seen;
    bool shared = false;
    for (const auto& lane : s.base.lanes) {
        shared = shared || !seen.insert(lane.controller).second;
        ids.push_back(lane.controller);
    }
    if (shared)
        for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = "lane" + std::to_string(i + 1);
    return ids;
}

QByteArray StudyRunsCsv::header(const core::StudySpec& s)
{
    QByteArray h = "index";
    for (const auto& v : core::variableNames(s)) h += ',' + QByteArray::fromStdString(v);
    for (const auto& p : lanePrefixes(s))
        for (const char* c :
             {"status", "success", "t_end", "settling_time", "iae", "peak_u", "rms_u_last_s", "chattering"})
            h += ',' + QByteArray::fromStdString(p) + '.' + c;
    return h + '\n';
}

QByteArray StudyRunsCsv::row(const core::StudySpec& s, const core::CellResult& cell)
{
    std::string r = std::to_string(cell.index);
    for (double v : core::cellValues(s, cell.index)) r += ',' + number(v);
    for (const auto& o : cell.lanes) {
        r += ',';
        r += core::statusWord(o.status);
        r += o.success ? ",1" : ",0";
        for (double v : {o.tEnd, o.settlingTime, o.iae, o.peakAbsU, o.rmsULastSecond, o.chatteringIndex})
            r += ',' + number(v);
    }
    r += '\n';
    return QByteArray::fromStdString(r);
}

std::optional<core::CellResult> StudyRunsCsv::parse(const core::StudySpec& s, const QByteArray& line, QString* why)
{
    const QList<QByteArray> f = line.split(',');
    const std::size_t nv = core::variableNames(s).size();
    const std::size_t lanes = s.base.lanes.size();
    auto fail = [&](const QString& w) {
        if (why) *why = w;
        return std::nullopt;
    };
    if (static_cast<std::size_t>(f.size()) != 1 + nv + lanes * kLaneColumns)
        return fail(QStringLiteral("%1 fields, expected %2").arg(f.size()).arg(1 + nv + lanes * kLaneColumns));
    bool ok = false;
    const qulonglong index = f[0].toULongLong(&ok);
    if (!ok || index >= core::cellCount(s)) return fail(QStringLiteral("no cell index '%1'").arg(QString(f[0])));
    core::CellResult cell;
    cell.index = static_cast<std::size_t>(index);
    cell.values = core::cellValues(s, cell.index);
    for (std::size_t l = 0; l < lanes; ++l) {
        const auto at = [&](std::size_t c) { return f[static_cast<qsizetype>(1 + nv + l * kLaneColumns + c)]; };
        core::LaneOutcome o;
        const auto status = core::statusFromWord(at(0).toStdString());
        if (!status) return fail(QStringLiteral("unknown status '%1'").arg(QString(at(0))));
        o.status = *status;
        if (at(1) != "0" && at(1) != "1") return fail(QStringLiteral("success is not 0 or 1"));
        o.success = at(1) == "1";
        double* fields[] = {&o.tEnd, &o.settlingTime, &o.iae, &o.peakAbsU, &o.rmsULastSecond, &o.chatteringIndex};
        for (std::size_t c = 0; c < 6; ++c) {
            const auto v = readNumber(at(2 + c));
            if (!v) return fail(QStringLiteral("'%1' is not a number").arg(QString(at(2 + c))));
            *fields[c] = *v;
        }
        cell.lanes.push_back(o);
    }
    return cell;
}

}  // namespace hsmc::io
