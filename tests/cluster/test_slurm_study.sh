#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `hsmc-cli study --slurm --submit` against a real Slurm: a private single-node cluster
# (packaging/cluster/start-slurm.sh) runs a 16×16 study as 4 array tasks and the merge after them;
# the merged files must equal a local `hsmc-cli study` byte for byte (the same computation, one
# machine: the reference comes from outside the Slurm path). Then one array task is cancelled: the
# merge must fail naming that shard, a re-run must resubmit that shard alone, a re-run while it is
# still pending must cancel the stale merge, and the final merge must succeed.
#   test_slurm_study.sh HSMC_CLI SOURCE_DIR       (exit 77: skipped)
set -uo pipefail

hsmc=$1
src=$2
spec=$src/resources/studies/pendubot-map-16x16.json

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

# Needs no cluster: --submit where sbatch is not on PATH is refused with exit 2, naming sbatch.
nowhere=$(mktemp -u /tmp/hsmc-nosbatch.XXXXXX)
msg=$(PATH=/nonexistent "$hsmc" study "$spec" --slurm --array-size 4 --submit --out "$nowhere" 2>&1)
code=$?
[ -e "$nowhere" ] && { rm -rf "$nowhere"; fail "without sbatch, --submit still wrote into --out"; }
[ "$code" -eq 2 ] && grep -q "sbatch is not on PATH" <<<"$msg" || fail "without sbatch: exit $code, '$msg'"
[ "$(id -u)" -eq 0 ] || skip "the cluster test needs root (it starts munged, slurmctld and slurmd)"
PATH=$PATH:/usr/sbin:/sbin
tools=(munged slurmctld slurmd sbatch squeue scontrol scancel sinfo)
missing() { local t; for t in "${tools[@]}"; do command -v "$t" >/dev/null 2>&1 || { echo "$t"; return 0; }; done; return 1; }
if tool=$(missing); then
  # packaging/bootstrap.sh test installs them; a test run on its own installs what it lacks.
  echo "$tool is missing: installing slurm-wlm and munge"
  DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 -q install -y --no-install-recommends \
    slurm-wlm munge >/dev/null 2>&1 || true
  tool=$(missing) && skip "$tool is missing and could not be installed: install slurm-wlm and munge"
fi

work=$(mktemp -d /tmp/hsmc-cluster-test.XXXXXX)
cluster=$work/cluster
status=1
cleanup() {
  "$src/packaging/cluster/stop-slurm.sh" "$cluster" || echo "warning: the cluster did not stop cleanly" >&2
  if [ "$status" -ne 0 ]; then
    echo "--- cluster logs (tail) ---"
    tail -n 15 "$cluster"/log/*.log 2>/dev/null
    for f in "$work"/*/slurm/*.out; do [ -f "$f" ] && { echo "--- $f"; cat "$f"; }; done
  fi
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

"$src/packaging/cluster/start-slurm.sh" "$cluster" || fail "the cluster did not start"
# shellcheck disable=SC1091
. "$cluster/env.sh"

# Its state, once it has ended (COMPLETED, FAILED, CANCELLED…), within 60 s (one timeout ends the
# test, so it stays within ctest's 180 s and its EXIT trap still stops the cluster).
wait_job() {
  local id=$1 state
  for _ in $(seq 300); do
    state=$(scontrol show job "$id" -o 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
    case "$state" in
      COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
        echo "$state"
        return 0
        ;;
    esac
    sleep 0.2
  done
  echo "job $id still '${state:-unknown}' after 60 s" >&2
  return 1
}
exit_code() { scontrol show job "$1" -o | sed -n 's/.*ExitCode=\([0-9]*\):.*/\1/p'; }
field() { sed -n "s/^$1: job\( array\)\? \([0-9]*\).*/\2/p" <<<"$2"; }
same_files() {
  local f n=0
  for f in "$work/local"/*; do
    cmp -s "$f" "$1/$(basename "$f")" || fail "$(basename "$f") from the cluster differs from the local study's"
    n=$((n + 1))
  done
  [ "$n" -ge 5 ] || fail "the local study wrote only $n files"
  echo "ok: the $n merged files equal the local study's byte for byte"
}

"$hsmc" study "$spec" --out "$work/local" >/dev/null 2>&1 || fail "the local study failed"

# 1. Four shards and the merge, as a user would submit them.
out=$("$hsmc" study "$spec" --slurm --array-size 4 --time 10 --mem 100M --submit --out "$work/a") || fail "submission failed: $out"
echo "$out"
array=$(field tasks "$out")
merge=$(field merge "$out")
[ -n "$array" ] && [ -n "$merge" ] || fail "no job ids printed"
grep -qx '#SBATCH --array=0-3' "$work/a/slurm/shards.sbatch" || fail "the array is not 0-3"
grep -qx '#SBATCH --time=10' "$work/a/slurm/shards.sbatch" || fail "--time is not an #SBATCH line"
grep -qx "#SBATCH --mem=100M" "$work/a/slurm/merge.sbatch" || fail "--mem is not an #SBATCH line of the merge"
grep -q "\"merge\": \"$merge\"" "$work/a/slurm/jobs.json" || fail "jobs.json lacks the merge job $merge"
[ "$(wait_job "$merge")" = COMPLETED ] || fail "the merge job $merge did not complete"
for k in 0 1 2 3; do [ -f "$work/a/shards/shard-$k-of-4.csv" ] || fail "shard $k is missing"; done
same_files "$work/a"
again=$("$hsmc" study "$spec" --slurm --array-size 4 --time 10 --mem 100M --submit --out "$work/a") || fail "re-run failed"
grep -q "nothing to do" <<<"$again" || fail "a re-run of a finished study submitted something: $again"

# Tuning restarts: an array of 2, seeds --seed + K, then tune merge after them.
out=$("$hsmc" tune --plant pendubot --budget 20 --seed 5 --slurm --restarts 2 --submit --out "$work/t") ||
  fail "tuning submission failed: $out"
merge=$(field merge "$out")
[ "$(wait_job "$merge")" = COMPLETED ] || fail "the tuning merge $merge did not complete"
[ -f "$work/t/tuned.json" ] || fail "the tuning merge wrote no tuned.json"
for k in 0 1; do
  grep -q "^$work/t/restarts/$k,$((5 + k))," "$work/t/restarts.csv" || fail "restart $k did not run with seed $((5 + k))"
done
echo "ok: 2 tuning restarts (seeds 5 and 6) merged"

# 2. Task 2 cancelled before it runs (everything submitted held, so no task can start first).
run() { "$hsmc" study "$spec" --slurm --array-size 4 --sbatch-arg=--hold --submit --out "$work/b"; }
out=$(run) || fail "submission failed: $out"
array=$(field tasks "$out")
merge=$(field merge "$out")
scancel "${array}_2" || fail "scancel ${array}_2 failed"
scontrol release "$array" 2>/dev/null
scontrol release "$merge" || fail "cannot release the merge job"
[ "$(wait_job "$merge")" = FAILED ] || fail "the merge of an incomplete study did not fail"
[ "$(exit_code "$merge")" != 0 ] || fail "the merge of an incomplete study exited 0"
log=$work/b/slurm/merge-job$merge.out
# Shard 2 and no other: tasks 0, 1 and 3 ran.
grep -q 'missing shards: 2 of 4' "$log" || fail "the merge's output does not name shard 2 alone: $(cat "$log")"
echo "ok: the merge failed: $(grep 'missing shards' "$log")"
[ -f "$work/b/runs.csv" ] && fail "the failed merge wrote runs.csv"

# 3. The same command again: shard 2 alone; and again while that is pending: the stale merge goes.
out=$(run) || fail "re-run failed: $out"
echo "$out"
array2=$(field tasks "$out")
merge2=$(field merge "$out")
grep -qx '#SBATCH --array=2' "$work/b/slurm/shards.sbatch" || fail "the re-run did not resubmit shard 2 alone"
grep -q '"array_tasks": "2"' "$work/b/slurm/jobs.json" || fail "jobs.json does not record the array 2"
out=$(run) || fail "second re-run failed: $out"
echo "$out"
grep -q "cancelled the stale merge job $merge2" <<<"$out" || fail "the stale merge $merge2 was not cancelled"
[ -z "$(field tasks "$out")" ] || fail "shard 2 was resubmitted while still pending"
merge3=$(field merge "$out")
[ "$(wait_job "$merge2")" = CANCELLED ] || fail "the stale merge $merge2 is not cancelled"
scontrol release "$array2" || fail "cannot release $array2"
scontrol release "$merge3" || fail "cannot release $merge3"
[ "$(wait_job "$merge3")" = COMPLETED ] || fail "the final merge $merge3 did not complete"
same_files "$work/b"

status=0
echo "PASS"
