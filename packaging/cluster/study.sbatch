#!/bin/bash
# SPDX-License-Identifier: MIT
# A robustness study as a Slurm job array, for submitting by hand (`hsmc-cli study STUDY --slurm
# --out DIR` writes the same, filled in, into DIR/slurm/). Edit the four paths and the #SBATCH
# lines, then:
#   id=$(sbatch --parsable study.sbatch)
#   sbatch --dependency=afterany:$id --wrap "$HSMC study merge $DIR --out $DIR"   # see below
# afterany, not afterok: the merge must run even when a task failed, so that it names the missing
# shards (and exits non-zero) instead of waiting for ever. To resubmit only what is missing:
#   hsmc-cli study STUDY --missing-shards N --out DIR        # prints e.g. 1,3
#   sbatch --parsable --array=1,3 study.sbatch               # --array on the command line wins
# DIR, STUDY and hsmc-cli must be on a filesystem every node sees.
#
#SBATCH --job-name=hsmc-study
# N tasks: shards 0 … N-1; keep N equal to SHARDS below.
#SBATCH --array=0-15
# %A: the array's job id, %a: the task (the shard).
#SBATCH --output=hsmc-study-%A-%a.out
# Each task's limit and resources; a 16x16 Pendubot map takes about a second in all.
#SBATCH --time=00:30:00
#SBATCH --cpus-per-task=4
#SBATCH --mem=2G
##SBATCH --partition=short
##SBATCH --account=myproject
##SBATCH --qos=normal

set -eu
HSMC=/shared/bin/hsmc-cli               # the hsmc-cli every node runs
STUDY=/shared/studies/my-study.json     # the study file (or :/studies/NAME.json, built in)
DIR=/shared/results/my-study            # the output folder, seen by every node
SHARDS=16                               # N, as in --array=0-(N-1)

# Shard K of N: the cells i with i mod N = K; leaves $DIR/shards/shard-K-of-N.csv when complete.
# Threads as Slurm granted (results do not depend on them).
exec "$HSMC" study "$STUDY" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$DIR"
