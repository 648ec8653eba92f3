// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli study STUDY --slurm … --out DIR` and `hsmc-cli tune … --slurm --restarts R … --out DIR`:
// instead of running here, write DIR/slurm/shards.sbatch (a job array: one study shard, or one
// tuning restart, per task) and DIR/slurm/merge.sbatch (the merge, after every task whatever
// happened: afterany), and with --submit submit both and record the job ids in DIR/slurm/jobs.json.
// The same command again submits only what is missing (shards without their file, restarts
// without tuned.json, leaving alone tasks still pending or running) and cancels a merge still
// pending from before. DIR must be on a filesystem every node sees.
#include <QStringList>

namespace hsmc::app {

/// Whether the arguments (after "study" or "tune") ask for the Slurm form.
[[nodiscard]] bool wantsSlurm(const QStringList& args);

int cmdStudySlurm(const QStringList& args);
int cmdTuneSlurm(const QStringList& args);

}  // namespace hsmc::app
