// SPDX-License-Identifier: MIT
#include "TraceCsvWriter.h"

#include "SafeFile.h"
#include "control/ControllerKind.h"

#include <QDir>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace hsmc::io {

namespace {

// Rows are handed to the file in blocks of about this size: few system calls, bounded memory.
constexpr std::streamoff kFlushBytes = 1 << 20;

/// The comment block: what the file is, how to read it, and the preset to replay it.
std::string commentBlock(const core::Scenario& s, const PresetInfo& info, const core::EventLog* events = nullptr)
{
    std::string text =
        "# HSMC Lab trace: one row per control sample and controller (column controller: HRSMC or HRFSMC).\n"
        "# SI units (s; rad or m; rad/s or m/s; u in N*m or N). pandas: read_csv(path, comment='#');\n"
        "# MATLAB: readtable(path, 'CommentStyle', '#'). To replay the run, strip '# ' from the lines\n"
        "# between the preset markers and load the result as a preset.\n";
    text += kPresetBegin;
    text += '\n';
    const QByteArray json = events ? presetToJson(PresetDocument{s, info, *events, {}}) : presetToJson(s, info);
    // The writer escapes newlines inside strings, so every JSON line is one comment line.
    for (const QByteArray& line : json.trimmed().split('\n')) {
        text += "# ";
        text.append(line.constData(), static_cast<std::size_t>(line.size()));
        text += '\n';
    }
    text += kPresetEnd;
    text += '\n';
    return text;
}

int subsystemsOf(const core::Scenario& s, QString* error, const char* verb)
{
    if (auto why = core::validate(s)) {
        if (error) *error = QStringLiteral("not %1: %2").arg(QLatin1String(verb), QString::fromStdString(*why));
        return 0;
    }
    return core::makePlant(s.plant, s.plantParams)->subsystems();
}

// The controller column's text for lane 0 and lane 1 of a valid scenario.
std::array<std::string, 2> laneNames(const core::Scenario& s)
{
    std::array<std::string, 2> names{laneName(Lane::Hrsmc), laneName(Lane::Hrfsmc)};
    for (std::size_t i = 0; i < 2 && i < s.lanes.size(); ++i)
        if (const auto* kind = core::findControllerKind(s.lanes[i].controller)) names[i] = kind->displayName;
    return names;
}

// Row k of each lane in turn, the order a live run produces them.
template <typename Row>
void interleave(std::span<const core::Sample> hrsmc, std::span<const core::Sample> hrfsmc, Row&& row)
{
    const std::size_t rows = std::max(hrsmc.size(), hrfsmc.size());
    for (std::size_t k = 0; k < rows; ++k) {
        if (k < hrsmc.size()) row(Lane::Hrsmc, hrsmc[k]);
        if (k < hrfsmc.size()) row(Lane::Hrfsmc, hrfsmc[k]);
    }
}

}  // namespace

const char* laneName(Lane lane)
{
    return lane == Lane::Hrsmc ? "HRSMC" : "HRFSMC";
}

QByteArray traceCsv(const core::Scenario& s, std::span<const core::Sample> hrsmc, std::span<const core::Sample> hrfsmc,
                    QString* error, const PresetInfo& info)
{
    const int n = subsystemsOf(s, error, "exported");
    if (n == 0) return {};
    std::ostringstream out;
    out << commentBlock(s, info);
    // A plant that is not its model adds what the controller saw and the input the plant got.
    core::CsvWriter csv(out, n, {"controller"}, !s.truePlant.ideal());
    csv.writeHeader();
    const std::array<std::string, 2> names = laneNames(s);
    interleave(hrsmc, hrfsmc, [&](Lane lane, const core::Sample& sample) {
        csv.writeRow(sample, std::span(&names[lane == Lane::Hrsmc ? 0 : 1], 1));
    });
    const std::string text = out.str();
    return QByteArray(text.data(), static_cast<qsizetype>(text.size()));
}

bool exportTraceCsv(const QString& path, const core::Scenario& s, std::span<const core::Sample> hrsmc,
                    std::span<const core::Sample> hrfsmc, QString* error, const PresetInfo& info)
{
    // Streamed rather than built in memory: a long run at 1 kHz is tens of MB of text.
    TraceCsvWriter writer;
    if (!writer.open(path, s, error, info)) return false;
    interleave(hrsmc, hrfsmc, [&](Lane lane, const core::Sample& sample) { writer.append(lane, sample); });
    return writer.commit(error);
}

TraceCsvWriter::TraceCsvWriter() = default;
TraceCsvWriter::~TraceCsvWriter()
{
    cancel();
}

bool TraceCsvWriter::open(const QString& path, const core::Scenario& s, QString* error, const PresetInfo& info,
                          const QByteArray& leadingComments, const core::EventLog* events)
{
    cancel();
    const int n = subsystemsOf(s, error, "exported");
    if (n == 0) return false;
    path_ = path;
    file_ = std::make_unique<SafeFile>(path);
    if (!file_->open(QIODevice::WriteOnly)) {
        if (error) *error = file_->errorString();
        file_.reset();
        return false;
    }
    names_ = laneNames(s);
    failed_ = false;
    buffer_.str({});
    buffer_.write(leadingComments.constData(), leadingComments.size());
    buffer_ << commentBlock(s, info, events);
    csv_.emplace(buffer_, n, std::vector<std::string>{"controller"}, !s.truePlant.ideal());
    csv_->writeHeader();
    return true;
}

bool TraceCsvWriter::isOpen() const
{
    return file_ != nullptr;
}

void TraceCsvWriter::append(Lane lane, const core::Sample& sample)
{
    if (!file_) return;
    csv_->writeRow(sample, std::span(&names_[lane == Lane::Hrsmc ? 0 : 1], 1));
    flush(false);
}

void TraceCsvWriter::flush(bool force)
{
    if (!force && buffer_.tellp() < kFlushBytes) return;
    const std::string block = buffer_.str();
    // After a failed write the file refuses to commit anyway; write nothing more.
    if (!failed_ && file_->write(block.data(), static_cast<qint64>(block.size())) != static_cast<qint64>(block.size()))
        failed_ = true;
    buffer_.str({});
}

bool TraceCsvWriter::commit(QString* error)
{
    if (!file_) {
        if (error) *error = QStringLiteral("could not save: the trace file was not opened");
        return false;
    }
    flush(true);
    const bool ok = !failed_ && file_->commit();
    if (!ok && error) *error = file_->errorString();
    if (!ok) file_->cancelWriting();
    file_.reset();
    csv_.reset();
    return ok;
}

void TraceCsvWriter::cancel()
{
    if (!file_) return;
    file_->cancelWriting();
    file_.reset();
    csv_.reset();
    buffer_.str({});
}

}  // namespace hsmc::io
