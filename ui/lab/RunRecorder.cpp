// SPDX-License-Identifier: MIT
#include "RunRecorder.h"

#include "io/TraceExport.h"

#include <QDir>
#include <QFile>

#include <cmath>
#include <cstring>
#include <type_traits>

namespace hsmc::ui {

namespace {
static_assert(std::is_trivially_copyable_v<core::Sample>, "samples are recorded as raw bytes");
constexpr qsizetype kRecord = static_cast<qsizetype>(sizeof(core::Sample));
constexpr qsizetype kPair = 2 * kRecord;
// Pairs read back per block when exporting.
constexpr std::size_t kReadPairs = 4096;

QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}
}  // namespace

RunRecorder::RunRecorder() = default;
RunRecorder::~RunRecorder() = default;

QString RunRecorder::budgetText()
{
    return QStringLiteral(
               "The run is recorded for File ▸ Export run to CSV, within %1 MiB: once that is full the oldest "
               "samples make room, so the CSV holds the most recent %2 samples per controller (%3 min at Ts = "
               "1 ms)")
        .arg(io::RunBudget::kRecordingBytes >> 20)
        .arg(kCapacity)
        .arg(static_cast<double>(kCapacity) * 1e-3 / 60.0, 0, 'f', 0);
}

void RunRecorder::start(const core::Scenario& s)
{
    scenario_ = s;
    edits_.clear();
    events_.clear();
    editsDropped_ = 0;
    eventsDropped_ = 0;
    batch_.clear();
    batchFirst_ = 0;
    total_ = 0;
    capacity_ = requestedCapacity_;
    firstT_ = 0.0;
    lastT_ = 0.0;
    error_.clear();
    file_ = std::make_unique<QTemporaryFile>(QDir::temp().filePath(QStringLiteral("hsmc-lab-run-XXXXXX.bin")));
    if (!file_->open()) {
        error_ = QStringLiteral("cannot create a temporary file for the recording in %1: %2")
                     .arg(native(QDir::tempPath()), file_->errorString());
        file_.reset();
    }
}

void RunRecorder::stop(const QString& why)
{
    error_ = QStringLiteral("the recording stopped: %1").arg(why);
    file_.reset();
    batch_.clear();
}

void RunRecorder::add(const SamplePair& p)
{
    if (!file_) return;
    if (batch_.isEmpty()) batchFirst_ = total_;
    const qsizetype at = batch_.size();
    batch_.resize(at + kPair);
    std::memcpy(batch_.data() + at, &p.lane[0], sizeof(core::Sample));
    std::memcpy(batch_.data() + at + kRecord, &p.lane[1], sizeof(core::Sample));
    if (total_ == 0) firstT_ = p.lane[0].t;
    ++total_;
    lastT_ = p.lane[0].t;
}

bool RunRecorder::writeAt(std::uint64_t pair, const char* data, std::size_t pairs)
{
    // Pair i lives in slot i mod capacity: contiguous runs of slots, wrapping at the end.
    while (pairs > 0) {
        const std::size_t slot = static_cast<std::size_t>(pair % capacity_);
        const std::size_t run = std::min(pairs, capacity_ - slot);
        const qint64 bytes = static_cast<qint64>(run) * kPair;
        if (!file_->seek(static_cast<qint64>(slot) * kPair) || file_->write(data, bytes) != bytes) return false;
        data += bytes;
        pair += run;
        pairs -= run;
    }
    return true;
}

void RunRecorder::flush()
{
    if (!file_ || batch_.isEmpty()) return;
    std::size_t pairs = static_cast<std::size_t>(batch_.size() / kPair);
    const char* data = batch_.constData();
    std::uint64_t first = batchFirst_;
    if (pairs > capacity_) {  // only the newest capacity() pairs of this batch are kept
        data += static_cast<qsizetype>(pairs - capacity_) * kPair;
        first += pairs - capacity_;
        pairs = capacity_;
    }
    if (!writeAt(first, data, pairs)) {
        stop(QStringLiteral("cannot write %1: %2").arg(native(file_->fileName()), file_->errorString()));
        return;
    }
    batch_.clear();
    if (rolled()) {
        // The oldest pair held is the one after the newest: read its time back for the labels.
        const std::uint64_t oldest = total_ - capacity_;
        double t = 0.0;
        if (file_->seek(static_cast<qint64>(oldest % capacity_) * kPair) &&
            file_->read(reinterpret_cast<char*>(&t), sizeof t) == static_cast<qint64>(sizeof t))
            firstT_ = t;
    }
}

void RunRecorder::addEvent(const core::Event& event)
{
    if (events_.size() < kMaxEdits)
        events_.add(event);
    else
        ++eventsDropped_;
}

bool RunRecorder::pairAt(double t, SamplePair* out)
{
    flush();
    if (!file_ || count() == 0 || !std::isfinite(t)) return false;
    const auto read = [this](std::uint64_t pair, SamplePair& p) {
        return file_->seek(static_cast<qint64>(pair % capacity_) * kPair) &&
               file_->read(reinterpret_cast<char*>(&p.lane[0]), kRecord) == kRecord &&
               file_->read(reinterpret_cast<char*>(&p.lane[1]), kRecord) == kRecord;
    };
    // Times grow with the pair index: bisect for the first pair at or after t, then take the
    // nearer of it and the one before.
    std::uint64_t lo = total_ - count(), hi = total_;
    SamplePair p;
    while (lo < hi) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        if (!read(mid, p)) return false;
        if (p.lane[0].t < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    const std::uint64_t at = std::min(lo, total_ - 1);
    if (!read(at, *out)) return false;
    if (at == total_ - count()) return true;
    SamplePair before;
    if (!read(at - 1, before)) return false;
    if (std::abs(t - before.lane[0].t) <= std::abs(out->lane[0].t - t)) *out = before;
    return true;
}

void RunRecorder::addEdit(double t, const QString& what)
{
    if (edits_.size() >= kMaxEdits) {
        ++editsDropped_;
        return;
    }
    edits_.push_back({t, what});
}

bool RunRecorder::exportCsv(const QString& path, const io::PresetInfo& info, QString* error)
{
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    flush();
    if (!file_) return fail(error_.isEmpty() ? QStringLiteral("nothing was recorded") : error_);
    if (!file_->flush()) return fail(QStringLiteral("cannot flush the recording: %1").arg(file_->errorString()));

    QByteArray head;
    if (!edits_.empty()) {
        head += "# The preset below is the run's starting point. Edits applied during the run (simulated time):\n";
        for (const Edit& e : edits_) {
            QString line = e.what;
            line.replace(QLatin1Char('\n'), QLatin1Char(' '));
            head += QStringLiteral("#   t = %1 s: %2\n").arg(e.t, 0, 'f', 4).arg(line).toUtf8();
        }
        if (editsDropped_ > 0)
            head += QStringLiteral("#   … and %1 later edits, not listed (more than %2)\n")
                        .arg(editsDropped_)
                        .arg(kMaxEdits)
                        .toUtf8();
    }
    if (rolled())
        head += QStringLiteral(
                    "# The recording rolled: it keeps the most recent %1 samples per controller (t = %2 … %3 s) "
                    "within its budget of %4 MiB; the %5 samples before them were dropped. The run itself started "
                    "at t = 0 from the preset below.\n")
                    .arg(count())
                    .arg(firstT_, 0, 'f', 4)
                    .arg(lastT_, 0, 'f', 4)
                    .arg(static_cast<qint64>(capacity_) * kPair >> 20)
                    .arg(total_ - count())
                    .toUtf8();

    // Streamed through io::TraceCsvWriter (one owner of the CSV format) straight to path: an
    // old file there is replaced only when everything was written.
    io::TraceCsvWriter writer;
    QString why;
    // The preset carries the events only when it has all of them: a replay with some edits
    // missing would not be this run.
    const bool replayable = editsDropped_ == 0 && eventsDropped_ == 0;
    if (!writer.open(path, scenario_, &why, info, head, replayable ? &events_ : nullptr)) return fail(why);
    std::vector<core::Sample> block(2 * kReadPairs);
    const std::uint64_t oldest = total_ - count();
    for (std::uint64_t k = oldest; k < total_;) {
        const std::size_t slot = static_cast<std::size_t>(k % capacity_);
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(
            {static_cast<std::uint64_t>(kReadPairs), total_ - k, static_cast<std::uint64_t>(capacity_ - slot)}));
        const qint64 bytes = static_cast<qint64>(n) * kPair;
        if (!file_->seek(static_cast<qint64>(slot) * kPair) ||
            file_->read(reinterpret_cast<char*>(block.data()), bytes) != bytes) {
            writer.cancel();
            return fail(QStringLiteral("the recording %1 cannot be read back: %2")
                            .arg(native(file_->fileName()), file_->errorString()));
        }
        for (std::size_t i = 0; i < n; ++i) {
            writer.append(io::Lane::Hrsmc, block[2 * i]);
            writer.append(io::Lane::Hrfsmc, block[2 * i + 1]);
        }
        k += n;
    }
    if (!writer.commit(&why)) return fail(why);
    return true;
}

}  // namespace hsmc::ui
