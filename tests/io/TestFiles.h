// SPDX-License-Identifier: MIT
#pragma once
// Whole-file read and write for the io tests (what they compare byte for byte).
#include <QByteArray>
#include <QFile>
#include <QString>

namespace hsmc::test {

inline QByteArray readAll(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.readAll();
}

inline bool writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

}  // namespace hsmc::test
