// SPDX-License-Identifier: MIT
#pragma once
// A study split into N shards, to run on N machines (a cluster's job array): shard K (0-based, so
// it is Slurm's SLURM_ARRAY_TASK_ID) holds the cells whose index i has i % N == K, so every cell
// is in exactly one shard whatever N, and each shard gets coarse and fine cells alike.
//
// `hsmc-cli study STUDY --shard K/N --out DIR` runs shard K, resumably (its cells so far in
// DIR/shards/shard-K-of-N.partial.csv), and when it is complete writes DIR/study.json (if absent)
// and then DIR/shards/shard-K-of-N.csv through SafeFile: a shard file exists only for a complete
// shard. Its first line names the shard and the study's SHA-256 ("# hsmc-lab study shard K of N;
// study sha256 H"), then come the runs.csv header and the shard's rows by cell index.
// `hsmc-cli study merge` (StudyMerge.h) combines them.
#include "StudyFile.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace hsmc::app {

struct ShardId {
    long long k = 0;
    long long n = 1;
};

class StudyShards {
public:
    /// "K/N" with 0 ≤ K < N, N ≥ 1; nullopt with *why set otherwise.
    [[nodiscard]] static std::optional<ShardId> parse(const QString& text, QString* why);
    [[nodiscard]] static bool holds(ShardId id, std::size_t cell)
    {
        return static_cast<long long>(cell % static_cast<std::size_t>(id.n)) == id.k;
    }
    /// "shard-K-of-N.csv", in DIR/shards.
    [[nodiscard]] static QString fileName(ShardId id);
    /// DIR/shards/shard-K-of-N.csv.
    [[nodiscard]] static QString filePath(const QString& dir, ShardId id);
    /// The shard file's first line (with its newline).
    [[nodiscard]] static QByteArray firstLine(const QByteArray& studyHash, ShardId id);
    /// Reads a shard file's first line back: its shard and study hash, or nullopt.
    [[nodiscard]] static std::optional<std::pair<ShardId, QByteArray>> readFirstLine(const QByteArray& line);

    /// `--shard K/N`: runs and writes shard id of the study into dir; an exit code.
    static int run(const io::StudyDocument& doc, const QString& dir, ShardId id, int threads);
    /// `--missing-shards N`: prints the shards of N not complete in dir, comma-separated; an exit code.
    static int printMissing(const io::StudyDocument& doc, const QString& dir, long long n);
};

}  // namespace hsmc::app
