// SPDX-License-Identifier: MIT
#pragma once
// Real faults for the `faults` suite, made by the test itself and undone afterwards:
// - FullDisk: a 64 KiB tmpfs mounted on a temporary folder and filled to the last byte (root
//   with CAP_SYS_ADMIN only; why() says why not otherwise);
// - FileSizeLimit / fileSizeLimitChild: RLIMIT_FSIZE, so that writes past a size fail with
//   EFBIG — a real kernel refusal any user can set up, for this process or a child;
// - special files in a temporary folder: character devices with the numbers of null (1,3),
//   zero (1,5) and full (1,7) (mknod: root only), FIFOs (mkfifo), a block device node;
//   never the system's /dev entries;
// - FifoDrain: a reader on a FIFO (opened before the writer, so the writer finds it), which
//   collects what arrives on a thread.
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QTemporaryDir>

#include <fcntl.h>
#include <poll.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <functional>
#include <thread>

namespace hsmc::test {

inline bool isRoot()
{
    return ::geteuid() == 0;
}

inline QByteArray nativePath(const QString& path)
{
    return QFile::encodeName(path);
}

inline QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<unreadable>");
}

inline bool putFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size() && f.flush();
}

/// The regular files in dir (a failed save must leave no temporary file behind).
inline QStringList filesIn(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::System | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

/// A 64 KiB tmpfs on a temporary folder. Call fill() after writing the files that must survive.
class FullDisk {
public:
    FullDisk()
    {
        if (!isRoot()) {
            why_ = QStringLiteral("mounting a tmpfs needs root");
            return;
        }
        if (::mount("tmpfs", nativePath(dir_.path()).constData(), "tmpfs", 0, "size=64k,mode=0755") != 0) {
            why_ = QStringLiteral("mount -t tmpfs failed: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
            return;
        }
        mounted_ = true;
    }
    ~FullDisk()
    {
        if (mounted_) ::umount2(nativePath(dir_.path()).constData(), MNT_DETACH);
    }
    FullDisk(const FullDisk&) = delete;
    FullDisk& operator=(const FullDisk&) = delete;

    [[nodiscard]] bool ok() const { return mounted_; }
    [[nodiscard]] const QString& why() const { return why_; }
    [[nodiscard]] QString path() const { return dir_.path(); }
    [[nodiscard]] QString filePath(const QString& name) const { return dir_.filePath(name); }

    /// Fills the file system: afterwards not one more byte fits (checked).
    bool fill()
    {
        const QByteArray filler = nativePath(dir_.filePath(QStringLiteral(".filler")));
        const int fd = ::open(filler.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) return false;
        char block[4096];
        std::memset(block, 'f', sizeof block);
        for (std::size_t size : {std::size_t{4096}, std::size_t{1}}) {
            while (::write(fd, block, size) == static_cast<ssize_t>(size)) {
            }
        }
        ::close(fd);
        // Proof: a new file cannot take a single byte.
        const QByteArray probe = nativePath(dir_.filePath(QStringLiteral(".probe")));
        const int p = ::open(probe.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const bool full = p >= 0 && ::write(p, "x", 1) < 0 && errno == ENOSPC;
        if (p >= 0) ::close(p);
        ::unlink(probe.constData());
        return full;
    }

private:
    QTemporaryDir dir_;
    QString why_;
    bool mounted_ = false;
};

/// While alive, this process cannot write a file past `bytes` (EFBIG; SIGXFSZ ignored).
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        ::getrlimit(RLIMIT_FSIZE, &old_);
        oldHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit lim{bytes, old_.rlim_max};
        ok_ = ::setrlimit(RLIMIT_FSIZE, &lim) == 0;
    }
    ~FileSizeLimit()
    {
        ::setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, oldHandler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;
    [[nodiscard]] bool ok() const { return ok_; }

private:
    rlimit old_{};
    void (*oldHandler_)(int) = SIG_DFL;
    bool ok_ = false;
};

/// The same limit for a child process (QProcess::setChildProcessModifier).
inline std::function<void()> fileSizeLimitChild(rlim_t bytes)
{
    return [bytes] {
        std::signal(SIGXFSZ, SIG_IGN);  // inherited through exec: writes fail with EFBIG instead
        rlimit lim{bytes, bytes};
        ::setrlimit(RLIMIT_FSIZE, &lim);
    };
}

/// A character device node dir/name with the given numbers (root only; empty otherwise).
inline QString makeCharDevice(const QTemporaryDir& dir, const QString& name, unsigned major, unsigned minor)
{
    const QString path = dir.filePath(name);
    if (::mknod(nativePath(path).constData(), S_IFCHR | 0666, makedev(major, minor)) != 0) return {};
    ::chmod(nativePath(path).constData(), 0666);  // the umask does not decide who may write
    return path;
}

/// A block device node (never opened by these tests: it must be refused before).
inline QString makeBlockDevice(const QTemporaryDir& dir, const QString& name)
{
    const QString path = dir.filePath(name);
    if (::mknod(nativePath(path).constData(), S_IFBLK | 0600, makedev(7, 200)) != 0) return {};
    return path;
}

inline QString makeFifo(const QTemporaryDir& dir, const QString& name)
{
    const QString path = dir.filePath(name);
    if (::mkfifo(nativePath(path).constData(), 0666) != 0) return {};
    ::chmod(nativePath(path).constData(), 0666);
    return path;
}

inline bool isCharDevice(const QString& path, unsigned major, unsigned minor)
{
    struct stat st {};
    return ::stat(nativePath(path).constData(), &st) == 0 && S_ISCHR(st.st_mode) && ::major(st.st_rdev) == major &&
           ::minor(st.st_rdev) == minor;
}

inline bool isFifo(const QString& path)
{
    struct stat st {};
    return ::stat(nativePath(path).constData(), &st) == 0 && S_ISFIFO(st.st_mode);
}

inline bool isBlockDevice(const QString& path)
{
    struct stat st {};
    return ::stat(nativePath(path).constData(), &st) == 0 && S_ISBLK(st.st_mode);
}

/// Reads a FIFO on a thread: opened at once (non-blocking, so no writer is needed yet), then
/// everything a writer sends until it closes, or until the timeout.
class FifoDrain {
public:
    explicit FifoDrain(const QString& path, std::chrono::milliseconds timeout = std::chrono::seconds(60))
    {
        fd_ = ::open(nativePath(path).constData(), O_RDONLY | O_NONBLOCK);
        if (fd_ < 0) return;
        thread_ = std::thread([this, timeout] {
            const auto end = std::chrono::steady_clock::now() + timeout;
            char buf[65536];
            while (std::chrono::steady_clock::now() < end && !stop_) {
                const ssize_t n = ::read(fd_, buf, sizeof buf);
                if (n > 0) {
                    data_.append(buf, static_cast<qsizetype>(n));
                    continue;
                }
                if (n == 0 && !data_.isEmpty()) break;  // the writer wrote and closed
                pollfd p{fd_, POLLIN, 0};
                ::poll(&p, 1, 50);
            }
        });
    }
    ~FifoDrain()
    {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        if (fd_ >= 0) ::close(fd_);
    }
    FifoDrain(const FifoDrain&) = delete;
    FifoDrain& operator=(const FifoDrain&) = delete;
    [[nodiscard]] bool ok() const { return fd_ >= 0; }
    /// Waits for the writer to finish, then returns what it sent.
    QByteArray take()
    {
        if (thread_.joinable()) thread_.join();
        return data_;
    }

private:
    int fd_ = -1;
    std::atomic<bool> stop_{false};
    std::thread thread_;
    QByteArray data_;
};

/// Keeps a FIFO open for writing without writing (a silent writer), while alive.
class SilentFifoWriter {
public:
    explicit SilentFifoWriter(const QString& path)
    {
        // A writer cannot open a FIFO non-blocking with no reader; O_RDWR opens at once on Linux
        // and counts as a writer.
        fd_ = ::open(nativePath(path).constData(), O_RDWR | O_NONBLOCK);
    }
    ~SilentFifoWriter()
    {
        if (fd_ >= 0) ::close(fd_);
    }
    SilentFifoWriter(const SilentFifoWriter&) = delete;
    SilentFifoWriter& operator=(const SilentFifoWriter&) = delete;
    [[nodiscard]] bool ok() const { return fd_ >= 0; }

private:
    int fd_ = -1;
};

}  // namespace hsmc::test
