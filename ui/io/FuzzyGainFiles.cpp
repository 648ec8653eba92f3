// SPDX-License-Identifier: MIT
#include "FuzzyGainFiles.h"

#include "SafeFile.h"  // writeFileAtomically

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace hsmc::io {

namespace {
QString shown(const QString& path)
{
    return QDir::toNativeSeparators(path);
}

core::FuzzyGainImport refused(const QString& why, QString* error, const QString& path)
{
    core::FuzzyGainImport r;
    r.problem = {0, why.toStdString()};
    if (error) *error = shown(path) + QStringLiteral(": ") + why;
    return r;
}
}  // namespace

std::optional<core::FuzzyFileFormat> FuzzyGainFiles::formatOf(const QString& path)
{
    return core::FuzzyGainFile::formatFromPath(QFileInfo(path).fileName().toStdString());
}

bool FuzzyGainFiles::save(const QString& path, const core::FuzzyParams& fuzzy, double sScale,
                          core::FuzzyFileFormat format, QString* error)
{
    std::string why;
    const auto text = core::FuzzyGainFile::write(fuzzy, sScale, format, &why);
    if (!text) {
        if (error) *error = QStringLiteral("%1 not saved: %2").arg(shown(path), QString::fromStdString(why));
        return false;
    }
    return writeFileAtomically(path, QByteArray::fromStdString(*text), error);
}

core::FuzzyGainImport FuzzyGainFiles::load(const QString& path, QString* error)
{
    const QFileInfo info(path);
    if (!info.exists()) return refused(QStringLiteral("no such file"), error, path);
    if (info.isDir()) return refused(QStringLiteral("is a folder, not a .fis or .fll file"), error, path);
    // A FIFO or a device would block or never end: refused before it is opened.
    if (!info.isFile()) return refused(QStringLiteral("is not a regular file"), error, path);
    if (info.size() > kMaxBytes)
        return refused(
            QStringLiteral("is %1 bytes, too large for a fuzzy system (at most %2)").arg(info.size()).arg(kMaxBytes),
            error, path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return refused(QStringLiteral("cannot open: ") + file.errorString(), error, path);
    const QByteArray bytes = file.read(kMaxBytes + 1);  // bounded even if the file grew since
    if (bytes.size() > kMaxBytes)
        return refused(QStringLiteral("grew past %1 bytes while being read").arg(kMaxBytes), error, path);
    const std::string_view text(bytes.constData(), std::size_t(bytes.size()));
    auto format = core::FuzzyGainFile::sniff(text);
    if (!format) format = formatOf(path);
    if (!format)
        return refused(QStringLiteral("is neither a .fis file ([System] …) nor a .fll file (Engine: …)"), error, path);
    auto result = core::FuzzyGainFile::read(text, *format);
    if (!result.ok() && error) *error = shown(path) + QStringLiteral(": ") + QString::fromStdString(result.message());
    return result;
}

}  // namespace hsmc::io
