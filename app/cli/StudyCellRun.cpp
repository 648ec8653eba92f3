// SPDX-License-Identifier: MIT
#include "StudyCellRun.h"

#include "CliCommands.h"
#include "Console.h"
#include "StopSignals.h"
#include "StudyCommand.h"
#include "StudyPartialFile.h"
#include "StudyProgress.h"

#include <map>

namespace hsmc::app {

int StudyCellRun::run(const core::StudySpec& s, const QByteArray& studyHash, const QString& partialPath,
                      const std::function<bool(std::size_t)>& wanted, int threads,
                      std::vector<core::CellResult>* results)
{
    StudyPartialFile partial;
    QString error;
    bool different = false;
    if (!partial.open(partialPath, s, studyHash, &error, &different)) {
        Console::err(QStringLiteral("hsmc-cli: ") + error +
                     (different ? QStringLiteral("; nothing was changed — choose another --out folder") : QString()) +
                     '\n');
        return different ? kExitUsage : kExitIo;
    }

    std::map<std::size_t, core::CellResult> all;
    for (const auto& [index, cell] : partial.done())
        if (wanted(index)) all.emplace(index, cell);
    std::vector<std::size_t> todo;
    std::size_t total = 0;
    for (const std::size_t i : core::coarseToFine(s)) {
        if (!wanted(i)) continue;
        ++total;
        if (!all.count(i)) todo.push_back(i);
    }
    if (!all.empty())
        Console::err(
            QStringLiteral("hsmc-cli: resuming: %1 of %2 cells were already done\n").arg(all.size()).arg(total));

    bool writeFailed = false;
    std::vector<core::CellResult> fresh;
    {
        StopSignals stopSignals;
        std::atomic<bool>& stop = StopSignals::flag();
        StudyProgress progress(total, all.size());
        core::StudyRunOptions options;
        options.threads = threads;
        options.cancel = &stop;
        options.progress = [&](std::size_t done, std::size_t, const core::CellResult& cell) {
            if (!writeFailed && !partial.append(cell)) {
                writeFailed = true;
                stop.store(true);  // nothing more is worth computing if it cannot be kept
            }
            progress.update(done);
        };
        fresh = core::runCells(s, todo, options);
        progress.finish();
    }
    if (writeFailed) {
        Console::err(QStringLiteral("hsmc-cli: the cells could not be recorded: ") + partial.errorString() + '\n');
        return kExitIo;
    }
    for (auto& c : fresh) all.emplace(c.index, std::move(c));
    if (all.size() < total) {
        Console::err(QStringLiteral("hsmc-cli: interrupted: %1 of %2 cells done and kept in %3; run the same "
                                    "command again to continue\n")
                         .arg(all.size())
                         .arg(total)
                         .arg(partialPath));
        return kExitInterrupted;
    }
    results->clear();
    results->reserve(all.size());
    for (auto& [index, cell] : all) results->push_back(std::move(cell));
    return kExitOk;
}

}  // namespace hsmc::app
