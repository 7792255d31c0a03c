#!/bin/bash
# ttlsim campaign job: the template `ttlsim slurm submit` renders (docs/slurm.md).
#
# `ttlsim slurm submit SPEC --out RESULTS ...` fills in every placeholder below (a NAME in double
# braces) and writes the rendered script to RESULTS.slurm/campaign-<K>.sbatch (K counts
# submissions); chained jobs resubmit that file.
# `--dry-run` prints it. For a site (modules, MPI launcher, file-system settings), copy this file,
# edit the "Site setup" block and pass `--template FILE` to `ttlsim slurm submit`.
#
# Options, from `ttlsim slurm submit`:
#   --nodes N          nodes of the allocation
#   --ntasks N         MPI ranks in all, rank 0 included (rank 0 schedules, ranks 1..N-1 work)
#   --time HH:MM:SS    time limit of each job (SLURM rounds it up to whole minutes)
#   --partition P      partition (omitted: the cluster's default)
#   --account A        account (omitted: the user's default)
#   --drain-seconds S  USR1 warning lead: --signal=B:USR1@S (SLURM may send it up to 60 s earlier)
#   --max-chain N      at most N jobs in one chain (this one included)
#   --launcher L       srun (srun --mpi=pmix) or mpirun (Open MPI's mpirun inside the allocation)
#
# How a job ends:
#   - SLURM sends USR1 to this batch shell S seconds (up to S+60) before the time limit. The shell
#     forwards it to the launcher, which forwards it to every rank: the runner drains (no new tasks,
#     running ones finish, results file closed valid) and exits 3 if tasks are left.
#   - The runner also exits 3 when tasks failed for an environment reason (memory, I/O, time
#     budget): the next job's --resume reruns them.
#   - Exit 3 and fewer than max-chain jobs so far: the next job is queued with
#     --dependency=afterany:<this job> and runs the campaign with --resume. The journal beside the
#     results file records every finished task, so no task runs twice and none is lost.
#   - Killed at the time limit (a task outlasted the drain lead: raise --drain-seconds): the
#     runner stops at once on TERM and the job chains the same way, within KillWait.
#   - Exit 4: every task ran, some failed deterministically (same inputs, same failure): no new
#     job; `ttlsim campaign status` lists them, `--resume --retry-failed` reruns them.
#   - Exit 0: complete. Any other exit (bad input 2, failure 1, scancel, preemption): no new job;
#     `ttlsim slurm submit ... --resume` continues by hand after the cause is fixed.
#
#SBATCH --job-name={{JOB_NAME}}
#SBATCH --nodes={{NODES}}
#SBATCH --ntasks={{NTASKS}}
#SBATCH --time={{TIME}}
#SBATCH --signal=B:USR1@{{DRAIN_SECONDS}}
#SBATCH --output={{STATE_DIR}}/job-%j.out
{{PARTITION_LINE}}
{{ACCOUNT_LINE}}

set -u
TTLSIM={{TTLSIM}}        # the ttlsim executable (must be visible on every node)
SPEC={{SPEC}}            # copy of the campaign spec taken at submission
OUT={{OUT}}              # results file; journal, lock, logs and this folder's jobs list sit beside it
STATE_DIR={{STATE_DIR}}  # RESULTS.slurm: rendered scripts, spec copies, job outputs, the jobs list
SCRIPT={{SCRIPT}}        # this script, as rendered (what a chained job resubmits)
MAX_CHAIN={{MAX_CHAIN}}
FIRST_RESUMES={{FIRST_RESUMES}}  # 1 when the first job of the chain continues an existing campaign
CHAIN=${1:-1}                    # position of this job in its chain (argument of chained submissions)

log() { echo "ttlsim-slurm: $(date -u +%FT%TZ) job ${SLURM_JOB_ID} (chain ${CHAIN}/${MAX_CHAIN}): $*"; }

# ---- Site setup: module loads, MPI and file-system settings (see docs/slurm.md) ----
{{SITE_SETUP}}
# ---- end of site setup ----

resume=""
if [ "$CHAIN" -gt 1 ] || [ "$FIRST_RESUMES" = 1 ]; then resume=--resume; fi
log "starting ${SLURM_NTASKS} rank(s) on ${SLURM_JOB_NODELIST}: {{LAUNCH}} $TTLSIM campaign run $SPEC --out $OUT $resume {{RUN_FLAGS}}"

# The runner runs in the background: bash runs a trap only once the foreground command ends, so
# with a foreground launcher USR1 would wait for the whole campaign. `wait` returns on a trapped
# signal, so the loop waits again until the launcher has really ended.
{{LAUNCH}} "$TTLSIM" campaign run "$SPEC" --out "$OUT" $resume {{RUN_FLAGS}} &
runner=$!
trap 'log "USR1 (time limit near): draining"; kill -USR1 "$runner" 2>/dev/null' USR1
# TERM comes from scancel, preemption or the time limit (when a drain did not end in time). The
# runner stops at once (finished tasks are safe in the journal). Only the time limit chains: the
# next job must be queued within KillWait, before SLURM's KILL.
timed_out=0
on_term() {
  if scontrol show job "$SLURM_JOB_ID" 2>/dev/null | grep -q 'Reason=TimeLimit'; then timed_out=1; fi
  log "TERM (time limit: $timed_out): stopping the runner"
  kill -TERM "$runner" 2>/dev/null
}
trap on_term TERM
while kill -0 "$runner" 2>/dev/null; do wait "$runner"; done
wait "$runner"  # bash keeps the status of an ended background job: this is the launcher's exit code
rc=$?
trap - USR1 TERM

# Stopped at the time limit: incomplete and resumable (unless it ended on its own: complete, bad
# input, or finished with deterministic failures).
if [ "$timed_out" = 1 ] && [ "$rc" -ne 0 ] && [ "$rc" -ne 2 ] && [ "$rc" -ne 4 ]; then rc=3; fi

case "$rc" in
  0)
    log "campaign complete"
    exit 0
    ;;
  3)
    if [ "$CHAIN" -ge "$MAX_CHAIN" ]; then
      log "tasks left, and this is job ${MAX_CHAIN} of at most ${MAX_CHAIN}: not chaining;" \
        "continue with: ttlsim slurm submit $SPEC --out $OUT --resume"
      exit 3
    fi
    # Submit from a clean SLURM environment: this job's SLURM_* variables must not steer the next.
    this_job=$SLURM_JOB_ID
    next=$(
      for v in $(compgen -e); do
        case "$v" in SLURM_CONF) ;; SLURM_*) unset "$v" ;; esac
      done
      sbatch --parsable --dependency="afterany:${this_job}" "$SCRIPT" $((CHAIN + 1))
    )
    src=$?
    next=${next%%;*}
    if [ "$src" -ne 0 ] || [ -z "$next" ]; then
      log "tasks left, but submitting the next job failed; continue with:" \
        "ttlsim slurm submit $SPEC --out $OUT --resume"
      exit 3
    fi
    echo "$next $((CHAIN + 1)) $(date -u +%FT%TZ) $SCRIPT" >>"$STATE_DIR/jobs"
    how="drained with tasks left"
    [ "$timed_out" = 1 ] && how="stopped at the time limit with tasks left"
    log "$how: queued job $next (chain $((CHAIN + 1))/${MAX_CHAIN}) to resume"
    exit 0
    ;;
  4)
    log "campaign finished, but tasks failed deterministically (their inputs fail the same way again):" \
      "not chaining; see: ttlsim campaign status $OUT; after fixing the cause, rerun them with:" \
      "ttlsim campaign run $SPEC --out $OUT --resume --retry-failed"
    exit 4
    ;;
  *)
    log "runner ended with exit code $rc: not chaining (2 = bad input, 1 = failure, >128 = killed by a signal);" \
      "see $STATE_DIR/job-${SLURM_JOB_ID}.out and $OUT.logs/; continue with: ttlsim slurm submit $SPEC --out $OUT --resume"
    exit "$rc"
    ;;
esac
