// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli study merge DIR… --out DIR`: combines the shard files of a study (StudyShards.h) from
// one or more folders into exactly the files `hsmc-cli study STUDY --out DIR` writes, byte for byte
// (the same writer, StudyFinalFiles). It merges only a whole study: every shard file must be of one
// study (the SHA-256 in its first line, and that study's study.json in an input folder) and one
// shard count N, each shard 0 … N−1 present exactly once, and together every cell exactly once.
// Otherwise it names every missing or duplicated shard (or the mixed studies or counts), writes
// nothing and exits with kExitUsage.
#include <QStringList>

namespace hsmc::app {

class StudyMerge {
public:
    /// args: what follows "study merge". An exit code.
    static int run(const QStringList& args);
};

}  // namespace hsmc::app
