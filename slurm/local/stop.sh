#!/usr/bin/env bash
# Stop a cluster started by slurm/local/start.sh and remove its folder.
#
#   slurm/local/stop.sh [--keep] [DIR]   # DIR default: the one in ${TMPDIR:-/tmp}/ttlsim-slurm-local.last
#
# Only processes recorded by that cluster are signalled: its jobs (scancel through its own
# slurm.conf), the step daemons listening on sockets in its spool folder, and slurmd, slurmctld and
# (when private) munged by their pid files in DIR/run, each checked against its expected name.
# --keep leaves DIR (config, logs) in place.
set -uo pipefail

KEEP=0
if [ "${1:-}" = "--keep" ]; then
  KEEP=1
  shift
fi
LAST="${TMPDIR:-/tmp}/ttlsim-slurm-local.last"
DIR=${1:-$(cat "$LAST" 2>/dev/null || true)}
[ -n "$DIR" ] || {
  echo "slurm/local/stop.sh: no DIR given and no $LAST" >&2
  exit 1
}
[ -f "$DIR/slurm.conf" ] && [ -d "$DIR/run" ] || {
  echo "slurm/local/stop.sh: $DIR is not a folder made by slurm/local/start.sh" >&2
  exit 1
}
DIR=$(cd "$DIR" && pwd -P)
export SLURM_CONF="$DIR/slurm.conf"

# PID from DIR/run/NAME.pid when that process is alive and is NAME.
pid_of() {
  local f="$DIR/run/$1.pid" pid
  [ -f "$f" ] || return 1
  pid=$(tr -cd '0-9' <"$f")
  [ -n "$pid" ] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ] && echo "$pid"
}

# TERM, then KILL after a grace period.
stop_pid() {
  local pid=$1
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}

# Step daemons of this cluster: the processes listening on unix sockets under DIR/spool.
step_pids() {
  ss -xlpn 2>/dev/null | awk -v d="$DIR/spool/" 'index($0, d) { while (match($0, /pid=[0-9]+/)) {
      print substr($0, RSTART + 4, RLENGTH - 4); $0 = substr($0, RSTART + RLENGTH) } }' | sort -u
}

if pid_of slurmctld >/dev/null; then
  jobs=$(squeue -h -o %i 2>/dev/null || true)
  if [ -n "$jobs" ]; then
    # shellcheck disable=SC2086
    scancel $jobs 2>/dev/null || true
    for _ in $(seq 150); do
      [ -z "$(squeue -h -t R,CG,S -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
fi
if pid=$(pid_of slurmd); then stop_pid "$pid"; fi
for pid in $(step_pids); do
  [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "slurmstepd" ] && stop_pid "$pid"
done
if pid=$(pid_of slurmctld); then stop_pid "$pid"; fi
if [ "$(cat "$DIR/run/munge.mode" 2>/dev/null)" = "private" ] && pid=$(pid_of munged); then stop_pid "$pid"; fi

if [ "$KEEP" -eq 0 ]; then
  rm -rf "$DIR"
  [ "$(cat "$LAST" 2>/dev/null)" = "$DIR" ] && rm -f "$LAST"
fi
exit 0
