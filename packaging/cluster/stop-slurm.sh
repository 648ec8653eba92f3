#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Stops the private cluster start-slurm.sh started in DIR: cancels its jobs, then ends slurmd,
# slurmctld and munged by the pids recorded in DIR (never by name: another Slurm may be running).
# Safe to call twice, or on a cluster that only half started.
#   packaging/cluster/stop-slurm.sh DIR
set -uo pipefail

[ $# -eq 1 ] || { echo "usage: stop-slurm.sh DIR" >&2; exit 1; }
dir=$(cd "$1" 2>/dev/null && pwd) || exit 0
PATH=$PATH:/usr/sbin:/sbin

alive() { [ -f "$dir/$1.pid" ] && kill -0 "$(cat "$dir/$1.pid")" 2>/dev/null; }

# Jobs first, while slurmctld and slurmd can still end their steps (slurmstepd is not ours to kill).
if alive slurmctld && [ -f "$dir/slurm.conf" ]; then
  export SLURM_CONF="$dir/slurm.conf"
  scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
  for _ in $(seq 50); do
    [ -z "$(squeue -h -t all -o %i 2>/dev/null | head -n 1)" ] && break
    [ -z "$(squeue -h -t RUNNING,COMPLETING,PENDING,CONFIGURING,SUSPENDED -o %i 2>/dev/null)" ] && break
    sleep 0.2
  done
fi

status=0
for name in slurmd slurmctld munged; do
  [ -f "$dir/$name.pid" ] || continue
  pid=$(cat "$dir/$name.pid")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then
      echo "stop-slurm: $name ($pid) did not stop on TERM; killing it" >&2
      kill -KILL "$pid" 2>/dev/null
      sleep 0.2
      kill -0 "$pid" 2>/dev/null && status=1
    fi
  fi
  rm -f "$dir/$name.pid"
done
exit $status
