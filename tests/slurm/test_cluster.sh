#!/usr/bin/env bash
# The private test cluster (slurm/local): two run side by side without disturbing each other;
# sinfo, srun, sbatch, squeue and scancel work; stop.sh leaves no daemon and no folder behind.
source "$(dirname "$0")/lib.sh"

start_cluster
A_DIR=$CLUSTER_DIR A_PIDS=$CLUSTER_PIDS
[ "$(sinfo -h -o %t)" = idle ] || fail "node not idle: $(sinfo)"
[ "$(srun -n 3 hostname | wc -l)" = 3 ] || fail "srun -n 3 hostname did not print 3 lines"
srun --mpi=pmix -n 3 "$TTLSIM" --version >/dev/null || fail "srun --mpi=pmix cannot start ttlsim"

# A second cluster at the same time: other ports, other state, its own jobs.
B_DIR=$("$SRC/slurm/local/start.sh" | tail -n 1)
B_PIDS=$(cat "$B_DIR"/run/*.pid)
port() { sed -n "s/^$1=//p" "$2/slurm.conf"; }
[ "$(port SlurmctldPort "$A_DIR")" != "$(port SlurmctldPort "$B_DIR")" ] || fail "both clusters use one slurmctld port"
job_b=$(SLURM_CONF=$B_DIR/slurm.conf sbatch --parsable -o "$WORK/b-%j.out" --wrap "sleep 300")
job_a=$(sbatch --parsable -o "$WORK/a-%j.out" --wrap "sleep 300")
for _ in $(seq 50); do
  [ "$(job_state "$job_a")" = RUNNING ] && [ "$(SLURM_CONF=$B_DIR/slurm.conf squeue -h -j "$job_b" -o %T)" = RUNNING ] && break
  sleep 0.2
done
[ "$(job_state "$job_a")" = RUNNING ] || fail "job $job_a on cluster A is $(job_state "$job_a")"
[ "$(squeue -h -o %i | wc -l)" = 1 ] || fail "cluster A sees jobs of cluster B: $(squeue)"
scancel "$job_a"
for _ in $(seq 50); do
  [ "$(job_state "$job_a")" = CANCELLED ] && break
  sleep 0.2
done
[ "$(job_state "$job_a")" = CANCELLED ] || fail "scancel: job $job_a is $(job_state "$job_a")"

# Stopping B (with its job still running) leaves A untouched, and leaves nothing of B.
B_JOB_PIDS=$(SLURM_CONF=$B_DIR/slurm.conf scontrol listpids "$job_b" | awk 'NR > 1 && $1 ~ /^[0-9]+$/ {print $1}')
[ -n "$B_JOB_PIDS" ] || fail "scontrol listpids shows no process of job $job_b on cluster B"
"$SRC/slurm/local/stop.sh" "$B_DIR"
for pid in $B_PIDS; do
  ! kill -0 "$pid" 2>/dev/null || fail "daemon $pid of cluster B survived stop.sh"
done
[ ! -e "$B_DIR" ] || fail "stop.sh left $B_DIR"
for pid in $B_JOB_PIDS; do
  ! kill -0 "$pid" 2>/dev/null || fail "process $pid of job $job_b outlived stop.sh of cluster B"
done
[ "$(srun -n 1 echo ok)" = ok ] || fail "cluster A broken after stopping cluster B"
for pid in $A_PIDS; do kill -0 "$pid" 2>/dev/null || fail "daemon $pid of cluster A died when B stopped"; done
note "two clusters side by side: OK"
