#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A private single-node Slurm cluster on localhost, for trying `hsmc-cli study --slurm` and for
# the cluster test: munged, slurmctld and slurmd with their configuration, state, logs, munge key
# and sockets all inside DIR, on ports of their own, so it neither needs nor touches a system
# Slurm or munge (and works in a container without systemd or cgroups). Needs root and the
# Debian packages slurm-wlm and munge.
#
#   packaging/cluster/start-slurm.sh DIR     start it (DIR is created); then
#   . DIR/env.sh                             points sbatch, squeue, scontrol and sinfo at it
#   packaging/cluster/stop-slurm.sh DIR      stop it (by the pids recorded in DIR)
set -euo pipefail

die() { printf 'start-slurm: %s\n' "$*" >&2; exit 1; }

[ $# -eq 1 ] || die "usage: start-slurm.sh DIR"
[ "$(id -u)" -eq 0 ] || die "needs root: slurmd runs jobs as their user, and SlurmUser is root here"
for tool in munged slurmctld slurmd sinfo; do
  command -v "$tool" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin:/sbin
  command -v "$tool" >/dev/null 2>&1 || die "$tool is missing: apt-get install slurm-wlm munge"
done

mkdir -p "$1"
dir=$(cd "$1" && pwd)
for name in munged slurmctld slurmd; do
  [ -f "$dir/$name.pid" ] && kill -0 "$(cat "$dir/$name.pid")" 2>/dev/null &&
    die "$dir already holds a running cluster (stop it with stop-slurm.sh $dir)"
done
# munged refuses a key or socket directory that others can write to.
chmod 0700 "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
chmod 0700 "$dir/munge"

# A TCP port nobody listens on (the cluster's own, so a system Slurm on 6817/6818 is left alone).
# The kernel's socket tables (hex ports, 2nd column "addr:port"): no need for ss or netstat.
used_ports=$(for h in $(awk 'FNR > 1 {sub(/.*:/, "", $2); print $2}' /proc/net/tcp /proc/net/tcp6 2>/dev/null); do
  echo $((16#$h))
done | sort -u)
free_port() {
  local p
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 20000))
    grep -qx "$p" <<<"$used_ports" || { [ "$p" != "${1:-}" ] && echo "$p" && return 0; }
  done
  die "no free TCP port found"
}
ctld_port=$(free_port)
slurmd_port=$(free_port "$ctld_port")

node=$(hostname -s)
cpus=$(nproc)
# Declared memory, so jobs asking --mem can run: 90 % of what the kernel reports (more than slurmd
# finds would drain the node).
mem_mb=$(awk '/^MemTotal:/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
sock="$dir/munge/munge.socket"

# The key: 1024 random bytes, readable by its owner only (munged checks).
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$dir/munge/munge.key"

cat >"$dir/slurm.conf" <<EOF
# A private single-node cluster written by packaging/cluster/start-slurm.sh.
ClusterName=hsmc-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/state/slurmctld.pidfile
SlurmdPidFile=$dir/spool/slurmd.pidfile
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
PlugStackConfig=$dir/plugstack.conf
# No systemd, no cgroups: track processes by their parent and bind no tasks.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# A restarted node is usable at once; finished jobs stay visible to scontrol for 5 minutes.
ReturnToService=2
MinJobAge=300
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MailProg=/bin/true
KillWait=5
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
: >"$dir/plugstack.conf"
printf 'export SLURM_CONF=%q\n' "$dir/slurm.conf" >"$dir/env.sh"
export SLURM_CONF="$dir/slurm.conf"

# Each daemon in the foreground of its own session, so its pid is the one we recorded.
start() {
  local name=$1
  shift
  setsid "$@" </dev/null >"$dir/log/$name.out" 2>&1 &
  echo $! >"$dir/$name.pid"
}
start munged munged --foreground --force --socket="$sock" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge/munged.pidfile" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed"
for _ in $(seq 100); do [ -S "$sock" ] && break; sleep 0.1; done
[ -S "$sock" ] || die "munged did not start; see $dir/log/munged.log"

# -c: a clean state each time (no jobs or node states left from an earlier run in DIR).
start slurmctld slurmctld -D -c -f "$dir/slurm.conf"
start slurmd slurmd -D -N "$node" -f "$dir/slurm.conf"

for _ in $(seq 150); do
  state=$(sinfo -h -N -n "$node" -o %t 2>/dev/null || true)
  case "$state" in idle) break ;; esac
  for name in munged slurmctld slurmd; do
    kill -0 "$(cat "$dir/$name.pid")" 2>/dev/null || {
      tail -n 20 "$dir/log/$name.out" "$dir/log/$name.log" 2>/dev/null >&2 || true
      "$(dirname "$0")/stop-slurm.sh" "$dir" || true
      die "$name stopped while starting; its log is above"
    }
  done
  sleep 0.2
done
if [ "$state" != idle ]; then
  "$(dirname "$0")/stop-slurm.sh" "$dir" || true
  die "the node did not become idle (state '${state:-unknown}'); see $dir/log"
fi
printf 'start-slurm: cluster up in %s (node %s, %s CPUs, ports %s/%s); run: . %s/env.sh\n' \
  "$dir" "$node" "$cpus" "$ctld_port" "$slurmd_port" "$dir"
