#!/usr/bin/env bash
# A private single-node Slurm on this machine, for the cluster back end's tests and for trying
# `foresight sweep --backend slurm` without a cluster (../shared/PLATFORM.md: the set-up that
# starts here). Everything lives in one folder: its own munge key, socket and daemon, slurm.conf,
# state, spool, logs and pid files, on ports of its own — a system munged or Slurm is not touched.
#
#   scripts/slurm_local.sh start DIR   # writes DIR/slurm.conf, starts munged, slurmctld, slurmd;
#                                      # prints the line to export (SLURM_CONF=DIR/slurm.conf)
#   scripts/slurm_local.sh stop DIR    # stops the three daemons by their pid files
#
# Needs root (slurmd runs jobs as their user) and Debian's slurm-wlm and munge (setup.sh).
# Environment: FORESIGHT_SLURM_PORT (slurmctld's port; slurmd uses the next one; default: the
# first free pair from 16817),
# FORESIGHT_SLURM_CPUS (the node's CPUs; default: nproc).
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)

stop_pid_file() {
  local f=$1
  [ -s "$f" ] || return 0
  local pid
  pid=$(cat "$f")
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  fi
  rm -f "$f"
}

case "$action" in
  stop)
    stop_pid_file "$dir/slurmd.pid"
    stop_pid_file "$dir/slurmctld.pid"
    stop_pid_file "$dir/munged.pid"
    exit 0
    ;;
  start) ;;
  *) usage ;;
esac

for tool in munged mungekey slurmctld slurmd sinfo; do
  command -v "$tool" >/dev/null || { echo "$0: $tool not found (install slurm-wlm and munge: scripts/setup.sh)" >&2; exit 3; }
done
[ "$(id -u)" -eq 0 ] || { echo "$0: must run as root (slurmd starts jobs as their user)" >&2; exit 3; }

# Ports: FORESIGHT_SLURM_PORT, or the first pair from 16817 on where nothing listens (two test
# runs on one machine, or a cluster of this script already running, get a pair each).
in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
if [ -n "${FORESIGHT_SLURM_PORT:-}" ]; then
  port=$FORESIGHT_SLURM_PORT
else
  port=16817
  while in_use "$port" || in_use $((port + 1)); do
    port=$((port + 2))
    [ "$port" -lt 16917 ] || { echo "$0: no free port pair in 16817-16916" >&2; exit 1; }
  done
fi
cpus=${FORESIGHT_SLURM_CPUS:-$(nproc)}
host=$(hostname -s)
mkdir -p "$dir/state" "$dir/spool"

# munge: a key and a daemon of our own (munged refuses keys others can read).
[ -s "$dir/munge.key" ] || mungekey --create --keyfile="$dir/munge.key" --force
chmod 600 "$dir/munge.key"
stop_pid_file "$dir/munged.pid"
munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" \
  2>>"$dir/munged.log"

cat > "$dir/slurm.conf" <<EOF
# Written by scripts/slurm_local.sh: a single-node Slurm for tests.
ClusterName=foresight
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
SchedulerType=sched/backfill
# Time limits are checked every few seconds and enforced at once (tests use short limits).
OverTimeLimit=0
KillWait=5
InactiveLimit=0
MinJobAge=300
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

stop_pid_file "$dir/slurmd.pid"
stop_pid_file "$dir/slurmctld.pid"
slurmctld -i -f "$dir/slurm.conf"
slurmd -f "$dir/slurm.conf"
export SLURM_CONF="$dir/slurm.conf"
for _ in $(seq 100); do
  if sinfo --noheader --format=%t 2>/dev/null | grep -qx idle; then
    echo "export SLURM_CONF=$dir/slurm.conf"
    exit 0
  fi
  sleep 0.2
done
echo "$0: the node did not become idle within 20 s; see $dir/slurmctld.log and $dir/slurmd.log" >&2
sinfo >&2 || true
exit 1
