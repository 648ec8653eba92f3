// SPDX-License-Identifier: MIT
#pragma once
// Runs some cells of a study (all of them, or one shard's) resumably: the cells already recorded
// in a partial file are read back, the others run coarse to fine and appended to it as they finish
// (StudyPartialFile), and SIGINT or SIGTERM stops after the cells in flight. Shared by
// `hsmc-cli study STUDY --out DIR` and `--shard K/N`, so a shard resumes exactly as a whole study does.
#include "study/StudyRunner.h"

#include <QByteArray>
#include <QString>

#include <functional>
#include <vector>

namespace hsmc::app {

class StudyCellRun {
public:
    /// Runs the cells for which wanted(index) holds, recording them in partialPath. Returns kExitOk
    /// with *results set (every wanted cell, by index), or the exit code after printing why
    /// (kExitInterrupted when stopped, the partial file kept).
    static int run(const core::StudySpec& s, const QByteArray& studyHash, const QString& partialPath,
                   const std::function<bool(std::size_t)>& wanted, int threads, std::vector<core::CellResult>* results);
};

}  // namespace hsmc::app
