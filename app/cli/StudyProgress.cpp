// SPDX-License-Identifier: MIT
#include "StudyProgress.h"

#include "Console.h"

#include <QString>

#include <unistd.h>

namespace hsmc::app {

namespace {

QString duration(double seconds)
{
    const auto s = static_cast<long long>(seconds + 0.5);
    if (s >= 3600)
        return QStringLiteral("%1:%2:%3")
            .arg(s / 3600)
            .arg(s / 60 % 60, 2, 10, QChar('0'))
            .arg(s % 60, 2, 10, QChar('0'));
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

}  // namespace

StudyProgress::StudyProgress(std::size_t total, std::size_t already)
    : total_(total), already_(already), terminal_(::isatty(2) == 1)
{
    clock_.start();
}

void StudyProgress::update(std::size_t doneNow)
{
    const qint64 now = clock_.elapsed();
    const bool last = already_ + doneNow >= total_;
    if (!last && now - lastPrint_ < (terminal_ ? 100 : 1000)) return;
    lastPrint_ = now;
    print(doneNow);
}

void StudyProgress::print(std::size_t doneNow)
{
    lastDone_ = doneNow;
    const std::size_t done = already_ + doneNow;
    const double seconds = static_cast<double>(clock_.elapsed()) / 1000.0;
    const double rate = seconds > 0.0 ? static_cast<double>(doneNow) / seconds : 0.0;
    QString line =
        QStringLiteral("cells %1/%2 (%3 %)")
            .arg(done)
            .arg(total_)
            .arg(total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0, 0, 'f', 0);
    if (rate > 0.0) {
        line += QStringLiteral(", %1 cells/s").arg(rate, 0, 'f', rate < 10 ? 2 : 1);
        if (done < total_)
            line += QStringLiteral(", about %1 left").arg(duration(static_cast<double>(total_ - done) / rate));
    }
    // The padding clears what a longer previous line left on a terminal.
    Console::err(terminal_ ? QStringLiteral("\r") + line.leftJustified(72) : line + '\n');
    printed_ = true;
}

void StudyProgress::finish()
{
    if (terminal_ && printed_) Console::err(QStringLiteral("\n"));
}

}  // namespace hsmc::app
