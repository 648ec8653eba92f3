// SPDX-License-Identifier: MIT
#include "TraceExport.h"

#include "BoundedReader.h"
#include "SafeFile.h"
#include "control/ControllerKind.h"

#include <QDir>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace hsmc::io {

namespace {

constexpr char kPresetBegin[] = "# --- preset ---";
constexpr char kPresetEnd[] = "# --- end preset ---";
// Rows are handed to the file in blocks of about this size: few system calls, bounded memory.
constexpr std::streamoff kFlushBytes = 1 << 20;
// Comments longer than this are not ours (a preset is a few kB); stop reading instead of
// scanning a huge file line by line.
constexpr qint64 kMaxCommentBytes = 2 << 20;

/// The comment block: what the file is, how to read it, and the preset to replay it.
std::string commentBlock(const core::Scenario& s, const PresetInfo& info)
{
    std::string text =
        "# HSMC Lab trace: one row per control sample and controller (column controller: HRSMC or HRFSMC).\n"
        "# SI units (s; rad or m; rad/s or m/s; u in N*m or N). pandas: read_csv(path, comment='#');\n"
        "# MATLAB: readtable(path, 'CommentStyle', '#'). To replay the run, strip '# ' from the lines\n"
        "# between the preset markers and load the result as a preset.\n";
    text += kPresetBegin;
    text += '\n';
    const QByteArray json = presetToJson(s, info);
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
    core::CsvWriter csv(out, n, {"controller"});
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
                          const QByteArray& leadingComments)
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
    buffer_ << commentBlock(s, info);
    csv_.emplace(buffer_, n, std::vector<std::string>{"controller"});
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

PresetResult presetFromCsvText(const QByteArray& csv)
{
    // Only the leading comment block is looked at: the preset is written before the header.
    QByteArray json;
    bool inPreset = false;
    bool found = false;
    qsizetype pos = 0;
    while (pos < csv.size()) {
        qsizetype end = csv.indexOf('\n', pos);
        if (end < 0) end = csv.size();
        QByteArray line = csv.mid(pos, end - pos);
        pos = end + 1;
        if (line.endsWith('\r')) line.chop(1);
        if (!line.startsWith('#')) break;
        if (line == kPresetBegin) {
            inPreset = true;
            json.clear();
        } else if (line == kPresetEnd) {
            found = inPreset;
            break;
        } else if (inPreset) {
            json += line.startsWith("# ") ? line.mid(2) : line.mid(1);
            json += '\n';
        }
    }
    if (!found) {
        PresetResult r;
        r.error = inPreset ? QStringLiteral("the preset in the CSV comments is cut off (no \"%1\" line)")
                                 .arg(QLatin1String(kPresetEnd))
                           : QStringLiteral("the CSV has no preset in its comments (no \"%1\" line)")
                                 .arg(QLatin1String(kPresetBegin));
        return r;
    }
    PresetResult r = presetFromJson(json);
    if (!r.ok()) r.error = QStringLiteral("the preset in the CSV comments: ") + r.error;
    return r;
}

PresetResult presetFromCsvComments(const QString& path)
{
    // Read just the comment block, bounded: the rows after it may be hundreds of MB, and a file
    // whose first "line" is 300 MB long must not be read whole before it is refused.
    BoundedReader::Limits limits;
    limits.maxBytes = kMaxCommentBytes;
    limits.what = QStringLiteral("the comment block of a trace CSV");
    limits.enough = [](const QByteArray& head) {
        // Enough once a whole line is the end marker, or once a line is not a comment.
        for (qsizetype pos = 0;;) {
            const qsizetype nl = head.indexOf('\n', pos);
            if (nl < 0) return pos < head.size() && head.at(pos) != '#';
            QByteArrayView line(head.constData() + pos, nl - pos);
            if (line.endsWith('\r')) line.chop(1);
            if (!line.startsWith('#') || line == QByteArrayView(kPresetEnd)) return true;
            pos = nl + 1;
        }
    };
    QString error;
    const auto head = BoundedReader::read(path, limits, &error);
    if (!head) {
        PresetResult r;
        r.error = error;
        return r;
    }
    return presetFromCsvText(*head);
}

}  // namespace hsmc::io
