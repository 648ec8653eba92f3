#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `hsmc-cli study --slurm` without --submit, so no Slurm is needed: the scripts it writes, the array
# of only the missing shards, options refused with exit 2, and the task script run by bash as a
# Slurm task would run it (SLURM_ARRAY_TASK_ID set) in a folder whose name needs quoting.
#   test_slurm_scripts.sh HSMC_CLI SOURCE_DIR
set -uo pipefail

hsmc=$1
spec=$2/resources/studies/pendubot-map-16x16.json
work=$(mktemp -d /tmp/hsmc-slurm-scripts.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A name with a space and a quote: the scripts must quote it for bash.
dir="$work/it's a map"
"$hsmc" study "$spec" --slurm --array-size 4 --partition short --time 1:30:00 --cpus-per-task 2 \
  --sbatch-arg=--constraint=avx2 --out "$dir" >/dev/null 2>&1 || fail "writing the scripts failed"
shards=$dir/slurm/shards.sbatch
merge=$dir/slurm/merge.sbatch
for line in '#SBATCH --array=0-3' '#SBATCH --partition=short' '#SBATCH --time=1:30:00' \
  '#SBATCH --cpus-per-task=2' '#SBATCH --constraint=avx2'; do
  grep -qxF -- "$line" "$shards" || fail "shards.sbatch lacks '$line'"
done
grep -q -- '--array' "$merge" && fail "the merge is not an array"
grep -qxF -- '#SBATCH --partition=short' "$merge" || fail "merge.sbatch lacks the partition"
[ -e "$dir/slurm/jobs.json" ] && fail "jobs.json written without --submit"

# Task 1 as Slurm would run it: shard 1 of 4 appears, nothing else.
SLURM_ARRAY_TASK_ID=1 bash "$shards" >/dev/null 2>&1 || fail "the task script failed"
[ -f "$dir/shards/shard-1-of-4.csv" ] || fail "task 1 did not write shard 1"
[ "$(find "$dir/shards" -name 'shard-*-of-4.csv' | wc -l)" -eq 1 ] || fail "task 1 wrote more than shard 1"
SLURM_ARRAY_TASK_ID=2 bash "$shards" >/dev/null 2>&1 || fail "the task script failed for task 2"

# Again: only shards 0 and 3 remain, as an array spec Slurm reads.
"$hsmc" study "$spec" --slurm --array-size 4 --out "$dir" >/dev/null 2>&1 || fail "re-writing the scripts failed"
grep -qxF '#SBATCH --array=0,3' "$shards" || fail "the re-written array is not 0,3: $(grep array "$shards")"
# The merge of an incomplete study fails, naming the two.
bash "$merge" >"$work/merge.out" 2>&1 && fail "the merge of 2 of 4 shards succeeded"
grep -q 'missing shards: 0, 3 of 4\|missing shards: 0,3 of 4' "$work/merge.out" ||
  fail "the merge does not name shards 0 and 3: $(cat "$work/merge.out")"

# Bad values: exit 2 and a message naming the option; nothing written.
refuse() {
  local what=$1
  shift
  local out code
  out=$("$hsmc" "$@" --out "$work/bad" 2>&1)
  code=$?
  [ "$code" -eq 2 ] || fail "$what: exit $code, not 2 ($out)"
  grep -q -- "$what" <<<"$out" || fail "$what: the message does not name it: $out"
  [ -e "$work/bad" ] && fail "$what: something was written"
  return 0
}
refuse --time study "$spec" --slurm --time 'ten minutes'
refuse --mem study "$spec" --slurm --mem 2GB
refuse --cpus-per-task study "$spec" --slurm --cpus-per-task 0
refuse --partition study "$spec" --slurm --partition 'a b'
refuse --array-size study "$spec" --slurm --array-size 0
refuse --array-size study "$spec" --slurm --array-size 257 # 16 × 16 = 256 cells
refuse --sbatch-arg study "$spec" --slurm --sbatch-arg constraint=avx2
refuse --restarts tune --slurm --budget 20
refuse bogus tune --slurm --restarts 2 --bogus
echo "PASS"
