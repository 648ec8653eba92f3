// SPDX-License-Identifier: MIT
#include "BoundedReader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#endif

namespace hsmc::io {

namespace {

constexpr qint64 kChunk = 64 * 1024;

QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}

QString sizeText(qint64 bytes)
{
    if (bytes >= (1 << 20) && bytes % (1 << 20) == 0) return QStringLiteral("%1 MiB").arg(bytes >> 20);
    if (bytes >= 1024 && bytes % 1024 == 0) return QStringLiteral("%1 KiB").arg(bytes >> 10);
    return QStringLiteral("%1 bytes").arg(bytes);
}

// why is a sentence with %1 where the path goes.
std::optional<QByteArray> failed(QString* error, const QString& path, const QString& why)
{
    if (error) *error = QString(why).replace(QStringLiteral("%1"), native(path));
    return std::nullopt;
}

QString tooLarge(const BoundedReader::Limits& l)
{
    return QStringLiteral("%1 is larger than ") + sizeText(l.maxBytes) + QStringLiteral(", too large for ") + l.what +
           QStringLiteral(" (nothing was loaded)");
}

// A regular file or a resource: the size is known, so refuse before reading. Read in chunks
// anyway, so `enough` can stop early and a file that grows while read stays bounded.
std::optional<QByteArray> readKnownSize(const QString& path, const BoundedReader::Limits& l, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return failed(error, path, QStringLiteral("cannot open %1: ") + file.errorString());
    if (!l.enough && file.size() > l.maxBytes) return failed(error, path, tooLarge(l));
    QByteArray bytes;
    while (true) {
        const QByteArray chunk = file.read(std::min(kChunk, l.maxBytes + 1 - bytes.size()));
        if (chunk.isEmpty()) {
            if (file.error() != QFileDevice::NoError)
                return failed(error, path, QStringLiteral("cannot read %1: ") + file.errorString());
            break;
        }
        bytes += chunk;
        if (l.enough && l.enough(bytes)) return bytes;
        if (bytes.size() > l.maxBytes) return failed(error, path, tooLarge(l));
    }
    return bytes;
}

#ifdef Q_OS_UNIX
// Anything that is not a regular file: non-blocking, polled with an idle timeout, bounded.
std::optional<QByteArray> readStream(const QString& path, const BoundedReader::Limits& l, QString* error)
{
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return failed(error, path, QStringLiteral("cannot open %1: ") + QString::fromLocal8Bit(std::strerror(errno)));
    QByteArray bytes;
    char buf[kChunk];
    std::optional<QByteArray> result;
    while (true) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            bytes.append(buf, static_cast<qsizetype>(n));
            if (l.enough && l.enough(bytes)) {
                result = bytes;
                break;
            }
            if (bytes.size() > l.maxBytes) {
                result = failed(error, path, tooLarge(l));
                break;
            }
            continue;
        }
        if (n == 0) {  // end of file; a FIFO with no writer (any more) ends here at once
            result = bytes;
            break;
        }
        if (errno == EINTR) continue;
        if (errno != EAGAIN && errno != EWOULDBLOCK) {
            result =
                failed(error, path, QStringLiteral("cannot read %1: ") + QString::fromLocal8Bit(std::strerror(errno)));
            break;
        }
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, l.idleTimeoutMs);
        if (ready == 0) {
            result = failed(error, path,
                            QStringLiteral("nothing arrived from %1 for ") + QString::number(l.idleTimeoutMs / 1000.0) +
                                QStringLiteral(" s (a FIFO or device whose writer is silent); nothing was loaded"));
            break;
        }
        if (ready < 0 && errno != EINTR) {
            result =
                failed(error, path, QStringLiteral("cannot read %1: ") + QString::fromLocal8Bit(std::strerror(errno)));
            break;
        }
    }
    ::close(fd);
    return result;
}
#endif

}  // namespace

std::optional<QByteArray> BoundedReader::read(const QString& path, const Limits& limits, QString* error)
{
    if (path.isEmpty()) return failed(error, path, QStringLiteral("no file name was given"));
    // (Every message below is a sentence naming the path, so a caller need not add it.)
    if (path.startsWith(u':')) return readKnownSize(path, limits, error);  // a Qt resource
#ifdef Q_OS_UNIX
    struct stat st {};
    if (::stat(QFile::encodeName(path).constData(), &st) != 0)
        return failed(error, path, QStringLiteral("cannot open %1: ") + QString::fromLocal8Bit(std::strerror(errno)));
    if (S_ISDIR(st.st_mode)) return failed(error, path, QStringLiteral("%1 is a folder, not a file"));
    if (!S_ISREG(st.st_mode)) return readStream(path, limits, error);
#else
    if (QFileInfo(path).isDir()) return failed(error, path, QStringLiteral("%1 is a folder, not a file"));
#endif
    return readKnownSize(path, limits, error);
}

}  // namespace hsmc::io
