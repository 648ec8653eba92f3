// SPDX-License-Identifier: MIT
#pragma once
// SafeFile: the one writer behind every output path of HSMC Lab (presets, the session, the
// autosave, trace CSVs of the CLI and the lab, image exports, the reproduction's report files).
//
// What it promises, whatever the target:
// - A regular file (or a new one) is written through QSaveFile: a temporary file beside the
//   target, renamed over it by commit() only when every write, the flush and the sync to disk
//   succeeded. Anything else — a full disk (ENOSPC), a file-size limit (EFBIG), an I/O error, a
//   byte budget — leaves the old file byte for byte as it was, and says so.
// - A character device (/dev/null, a terminal) or a FIFO that already exists is written in
//   place: it is never replaced by a regular file, even by root. A FIFO nobody reads from is
//   refused at once instead of blocking. A block device, a socket or a folder is refused.
// - Every write is checked. QSaveFile alone is not enough: it buffers small writes and, when
//   the final flush fails, still renames the truncated file over the old one and reports
//   success (Qt 6.4: its write-error flag is only set by writes, not by the flush in commit()).
//   So both the temporary file and a device are opened unbuffered, and commit() flushes and
//   syncs explicitly and checks each step.
// - Every message names the path and says that the file was NOT saved.
//
// SafeFile is a QIODevice: QImage::save, QSvgGenerator, QPdfWriter and std::ostream adapters
// write into it like into a QSaveFile. Used from one thread at a time.
#include <QIODevice>
#include <QString>

#include <memory>

class QFileDevice;

namespace hsmc::io {

class SafeFile final : public QIODevice {
    Q_OBJECT
public:
    /// Writes to path (a file name; "-" is not special here).
    explicit SafeFile(QString path, QObject* parent = nullptr);
    /// Writes in place to an already open descriptor (e.g. 1 for standard output), which stays
    /// open afterwards; name is what messages call it ("standard output").
    SafeFile(int fd, QString name, QObject* parent = nullptr);
    ~SafeFile() override;  ///< an uncommitted file is discarded; the old one stays

    /// At most this many bytes may be written (0: no limit, the default). A write past the
    /// budget fails like a full disk, with budgetHint (e.g. "raise it with --max-bytes") in the
    /// message.
    void setByteBudget(qint64 maxBytes, QString budgetHint = {});

    /// Only QIODevice::WriteOnly (Unbuffered and Text are ignored). False with errorString()
    /// set when the target cannot be written (no folder, no permission, a folder, a FIFO with no
    /// reader, a block device).
    bool open(OpenMode mode) override;
    /// Finishes: flush, sync, rename over the target (regular files). False with errorString()
    /// when anything failed, in which case the old file is untouched. The device is closed
    /// afterwards either way.
    bool commit();
    /// Drops what was written; an old file stays as it was.
    void cancelWriting();
    /// The same as cancelWriting(): only commit() keeps what was written.
    void close() override;

    /// True when the target is written in place (a device, a FIFO, a descriptor).
    [[nodiscard]] bool inPlace() const { return inPlace_; }
    /// True once a write failed (later writes are refused, commit() will fail).
    [[nodiscard]] bool failed() const { return failed_; }
    [[nodiscard]] qint64 bytesWritten() const { return written_; }
    [[nodiscard]] const QString& path() const { return path_; }
    [[nodiscard]] bool isSequential() const override { return true; }

protected:
    qint64 readData(char*, qint64) override { return -1; }
    qint64 writeData(const char* data, qint64 len) override;

private:
    bool fail(const QString& why);
    bool finish();
    bool openInPlace(int flags);
    void discard();
    QString path_;
    int fd_ = -1;  // the descriptor of the fd constructor
    std::unique_ptr<QFileDevice> file_;
    bool inPlace_ = false;
    bool failed_ = false;
    bool existed_ = false;
    qint64 written_ = 0;
    qint64 budget_ = 0;
    QString budgetHint_;
};

/// Writes bytes to path through SafeFile: afterwards either the whole new content is there, or
/// the old file is untouched (a device or FIFO gets the bytes in place). On failure returns
/// false and sets *error to a sentence naming the path, the reason and that it was not saved.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error = nullptr);

}  // namespace hsmc::io
