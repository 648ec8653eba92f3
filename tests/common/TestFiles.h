// SPDX-License-Identifier: MIT
#pragma once
// Reading and writing the small files a test hands the product or reads back from it.
#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <cstdlib>

namespace hsmc::test {

/// The whole file, or empty when it cannot be read (a missing output compares unequal to any text).
inline QByteArray readFile(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Writes text to dir/name and returns the path; a test that cannot write its input stops.
inline QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size()) qFatal("cannot write %s", qPrintable(path));
    return path;
}

}  // namespace hsmc::test
