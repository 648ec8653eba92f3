#include "RunRecorder.h"

#include "io/TraceExport.h"

#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QTemporaryDir>

#include <cstring>
#include <type_traits>

namespace hsmc::ui {

namespace {
static_assert(std::is_trivially_copyable_v<core::Sample>, "samples are recorded as raw bytes");
constexpr qsizetype kRecord = static_cast<qsizetype>(sizeof(core::Sample));
constexpr qsizetype kCopyBlock = 4 << 20;

QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}
}  // namespace

RunRecorder::RunRecorder() = default;
RunRecorder::~RunRecorder() = default;

void RunRecorder::start(const core::Scenario& s)
{
    scenario_ = s;
    edits_.clear();
    batch_.clear();
    count_ = 0;
    lastT_ = 0.0;
    capped_ = false;
    error_.clear();
    file_ = std::make_unique<QTemporaryFile>(QDir::temp().filePath(QStringLiteral("hsmc-lab-run-XXXXXX.bin")));
    if (!file_->open()) {
        error_ = QStringLiteral("cannot create a temporary file for the recording in %1: %2")
                     .arg(native(QDir::tempPath()), file_->errorString());
        file_.reset();
    }
}

void RunRecorder::add(const SamplePair& p)
{
    if (!file_ || capped_) return;
    if (p.lane[0].t > kMaxSeconds + 1e-9 || count_ >= kMaxSamples) {
        capped_ = true;
        return;
    }
    const qsizetype at = batch_.size();
    batch_.resize(at + 2 * kRecord);
    std::memcpy(batch_.data() + at, &p.lane[0], sizeof(core::Sample));
    std::memcpy(batch_.data() + at + kRecord, &p.lane[1], sizeof(core::Sample));
    ++count_;
    lastT_ = p.lane[0].t;
}

void RunRecorder::flush()
{
    if (!file_ || batch_.isEmpty()) return;
    if (file_->write(batch_) != batch_.size()) {
        error_ = QStringLiteral("the recording stopped: cannot write %1: %2")
                     .arg(native(file_->fileName()), file_->errorString());
        file_.reset();
        capped_ = true;
    }
    batch_.clear();
}

void RunRecorder::addEdit(double t, const QString& what)
{
    if (capped_) return;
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

    // The destination first: a bad path fails before any work.
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        return fail(QStringLiteral("cannot write %1: %2").arg(native(path), out.errorString()));

    // The rows through io::TraceCsvWriter into a scratch file, then the comments + that file into
    // the destination: the CSV format has one owner, and the destination appears in one rename.
    QTemporaryDir scratch;
    if (!scratch.isValid())
        return fail(QStringLiteral("cannot create a temporary folder: %1").arg(scratch.errorString()));
    const QString body = scratch.filePath(QStringLiteral("trace.csv"));
    io::TraceCsvWriter writer;
    QString why;
    if (!writer.open(body, scenario_, &why, info)) return fail(why);
    QFile in(file_->fileName());
    if (!in.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot read the recording %1: %2").arg(native(in.fileName()), in.errorString()));
    core::Sample s[2];
    for (std::size_t k = 0; k < count_; ++k) {
        if (in.read(reinterpret_cast<char*>(s), 2 * kRecord) != 2 * kRecord)
            return fail(QStringLiteral("the recording %1 is cut short").arg(native(in.fileName())));
        writer.append(io::Lane::Hrsmc, s[0]);
        writer.append(io::Lane::Hrfsmc, s[1]);
    }
    if (!writer.commit(&why)) return fail(why);

    QByteArray head;
    if (!edits_.empty()) {
        head += "# The preset below is the run's starting point. Edits applied during the run (simulated time):\n";
        for (const Edit& e : edits_) {
            QString line = e.what;
            line.replace(QLatin1Char('\n'), QLatin1Char(' '));
            head += QStringLiteral("#   t = %1 s: %2\n").arg(e.t, 0, 'f', 4).arg(line).toUtf8();
        }
    }
    if (capped_)
        head += QStringLiteral(
                    "# The recording was capped: it holds the first %1 s of simulated time (%2 samples per "
                    "controller); the run went on after that.\n")
                    .arg(lastT_, 0, 'f', 3)
                    .arg(count_)
                    .toUtf8();
    QFile csv(body);
    if (!csv.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot read %1: %2").arg(native(body), csv.errorString()));
    if (out.write(head) != head.size())
        return fail(QStringLiteral("cannot write %1: %2").arg(native(path), out.errorString()));
    while (!csv.atEnd()) {
        const QByteArray block = csv.read(kCopyBlock);
        if (block.isEmpty() && csv.error() != QFileDevice::NoError)
            return fail(QStringLiteral("cannot read %1: %2").arg(native(body), csv.errorString()));
        if (out.write(block) != block.size())
            return fail(QStringLiteral("cannot write %1: %2").arg(native(path), out.errorString()));
    }
    if (!out.commit()) return fail(QStringLiteral("cannot write %1: %2").arg(native(path), out.errorString()));
    return true;
}

}  // namespace hsmc::ui
