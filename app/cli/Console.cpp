// SPDX-License-Identifier: MIT
#include "Console.h"

#include "SafeFile.h"

namespace hsmc::app {

bool Console::write(int fd, const QString& text, QString* why)
{
    io::SafeFile file(fd, fd == 2 ? QStringLiteral("standard error") : QStringLiteral("standard output"));
    const QByteArray bytes = text.toUtf8();
    const bool ok = file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit();
    if (!ok && why) *why = file.errorString();
    return ok;
}

bool Console::out(const QString& text)
{
    QString why;
    if (write(1, text, &why)) return true;
    err(QStringLiteral("hsmc-cli: %1\n").arg(why));
    return false;
}

void Console::err(const QString& text)
{
    (void)write(2, text);
}

}  // namespace hsmc::app
