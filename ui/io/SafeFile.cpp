// SPDX-License-Identifier: MIT
#include "SafeFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#ifdef Q_OS_UNIX
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#endif

namespace hsmc::io {

namespace {
QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}

#ifdef Q_OS_UNIX
QString systemError(int code)
{
    return QString::fromLocal8Bit(std::strerror(code));
}
#endif
}  // namespace

SafeFile::SafeFile(QString path, QObject* parent) : QIODevice(parent), path_(std::move(path)) {}

SafeFile::SafeFile(int fd, QString name, QObject* parent) : QIODevice(parent), path_(std::move(name)), fd_(fd) {}

SafeFile::~SafeFile()
{
    discard();
}

void SafeFile::setByteBudget(qint64 maxBytes, QString budgetHint)
{
    budget_ = maxBytes;
    budgetHint_ = std::move(budgetHint);
}

bool SafeFile::fail(const QString& why)
{
    failed_ = true;
    QString text = fd_ >= 0 ? QStringLiteral("writing to %1 failed: %2").arg(path_, why)
                            : QStringLiteral("%1 was NOT saved: %2").arg(native(path_), why);
    if (fd_ < 0 && inPlace_ && written_ > 0)
        text += QStringLiteral(" (it is written in place, so it may hold part of the output)");
    else if (fd_ < 0 && existed_ && !inPlace_)
        text += QStringLiteral("; the file that was there is unchanged");
    setErrorString(text);
    discard();
    return false;
}

void SafeFile::discard()
{
    if (!file_) return;
    if (auto* save = qobject_cast<QSaveFile*>(file_.get())) save->cancelWriting();
    file_.reset();  // QSaveFile's destructor removes its temporary file, never the target
}

void SafeFile::cancelWriting()
{
    discard();
    if (QIODevice::isOpen()) QIODevice::close();
}

void SafeFile::close()
{
    cancelWriting();
}

bool SafeFile::openInPlace(int flags)
{
    inPlace_ = true;
    auto file = std::make_unique<QFile>();
#ifdef Q_OS_UNIX
    int fd = fd_;
    if (fd < 0) {
        // Non-blocking open: a FIFO with no reader fails now (ENXIO) instead of blocking, and a
        // device that waits on open (a modem line) does not hang either. Writes then block as
        // usual, so the bytes are not lost to EAGAIN.
        fd = ::open(QFile::encodeName(path_).constData(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC | flags);
        if (fd < 0) {
            const int e = errno;
            return fail(e == ENXIO ? QStringLiteral("it is a FIFO and no program is reading from it") : systemError(e));
        }
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
            ::close(fd);
            return fail(QStringLiteral("it changed while being opened"));
        }
        const int fl = ::fcntl(fd, F_GETFL);
        if (fl >= 0) (void)::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    }
    if (!file->open(fd, QIODevice::WriteOnly | QIODevice::Unbuffered,
                    fd_ < 0 ? QFileDevice::AutoCloseHandle : QFileDevice::DontCloseHandle)) {
        if (fd_ < 0) ::close(fd);
        return fail(file->errorString());
    }
#else
    (void)flags;
    if (fd_ >= 0 ? !file->open(fd_, QIODevice::WriteOnly | QIODevice::Unbuffered, QFileDevice::DontCloseHandle)
                 : (file->setFileName(path_), !file->open(QIODevice::WriteOnly | QIODevice::Unbuffered)))
        return fail(file->errorString());
#endif
    file_ = std::move(file);
    return QIODevice::open(QIODevice::WriteOnly | QIODevice::Unbuffered);
}

bool SafeFile::open(OpenMode mode)
{
    if (QIODevice::isOpen()) {
        setErrorString(QStringLiteral("%1 is already open").arg(native(path_)));
        return false;
    }
    failed_ = false;
    existed_ = false;
    inPlace_ = false;
    written_ = 0;
    setErrorString({});
    if (!(mode & QIODevice::WriteOnly) || (mode & (QIODevice::ReadOnly | QIODevice::Append)))
        return fail(QStringLiteral("it can only be opened for writing"));
    if (fd_ >= 0) return openInPlace(0);
    if (path_.isEmpty()) return fail(QStringLiteral("no file name was given"));

#ifdef Q_OS_UNIX
    struct stat st {};
    if (::stat(QFile::encodeName(path_).constData(), &st) == 0) {
        existed_ = true;
        if (S_ISDIR(st.st_mode)) return fail(QStringLiteral("it is a folder"));
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return openInPlace(0);
        if (!S_ISREG(st.st_mode))
            return fail(QStringLiteral("it is a %1; HSMC Lab writes to files, character devices and FIFOs only")
                            .arg(S_ISBLK(st.st_mode) ? QStringLiteral("block device") : QStringLiteral("socket")));
    }
#else
    existed_ = QFileInfo::exists(path_);
    if (QFileInfo(path_).isDir()) return fail(QStringLiteral("it is a folder"));
#endif
    // QSaveFile's direct-write fallback stays off: where no temporary file can be made beside
    // the target, the save fails instead of truncating the target in place.
    auto save = std::make_unique<QSaveFile>(path_);
    if (!save->open(QIODevice::WriteOnly | QIODevice::Unbuffered)) return fail(save->errorString());
    file_ = std::move(save);
    return QIODevice::open(QIODevice::WriteOnly | QIODevice::Unbuffered);
}

qint64 SafeFile::writeData(const char* data, qint64 len)
{
    if (failed_ || !file_) return -1;
    if (budget_ > 0 && written_ + len > budget_) {
        fail(QStringLiteral("the output would pass its budget of %1 bytes%2")
                 .arg(budget_)
                 .arg(budgetHint_.isEmpty() ? QString() : QStringLiteral(" (") + budgetHint_ + u')'));
        return -1;
    }
    // A short write is not an error yet (a file-size limit or a full disk may take part of the
    // block): write the rest, and the next write says why it failed.
    for (qint64 done = 0; done < len;) {
        const qint64 n = file_->write(data + done, len - done);
        if (n <= 0) {
            fail(file_->errorString().isEmpty() ? QStringLiteral("a write failed") : file_->errorString());
            return -1;
        }
        done += n;
    }
    written_ += len;
    return len;
}

bool SafeFile::commit()
{
    const bool ok = finish();
    if (QIODevice::isOpen()) QIODevice::close();
    return ok;
}

bool SafeFile::finish()
{
    if (!file_) {
        if (!failed_) setErrorString(QStringLiteral("%1 was NOT saved: it was not opened").arg(native(path_)));
        return false;
    }
    if (failed_) return false;
    if (!file_->flush() || file_->error() != QFileDevice::NoError) return fail(file_->errorString());
#ifdef Q_OS_UNIX
    // QSaveFile::commit() syncs too but ignores the result; a file system that reserves space
    // late (NFS, some ext4 and xfs set-ups) reports ENOSPC or EIO only here.
    if (!inPlace_ && ::fsync(file_->handle()) != 0 && errno != EINVAL && errno != EROFS)
        return fail(systemError(errno));
#endif
    if (auto* save = qobject_cast<QSaveFile*>(file_.get())) {
        if (!save->commit()) return fail(save->errorString());
    } else {
        file_->close();
    }
    file_.reset();
    return true;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error)
{
    SafeFile file(path);
    const bool ok = file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit();
    if (!ok && error) *error = file.errorString();
    return ok;
}

}  // namespace hsmc::io
