#!/usr/bin/env bash
# scancel of a running campaign job, then `ttlsim slurm submit --resume`: a cancelled job does not
# chain, the resubmission completes the campaign, only tasks that were running at the cancel are
# rerun, and the results equal those of the same spec without SLURM. Launcher: Open MPI's mpirun
# inside the allocation.
source "$(dirname "$0")/lib.sh"
start_cluster
cd "$WORK" || exit 1

# 16 seeds × 1 DWS level = 16 simulations of 2 s (32 tasks): 16 s with two workers.
write_spec cancel.toml cancel 16 2 "1e-10"
start_reference cancel.toml ref.h5
job=$("$TTLSIM" slurm submit cancel.toml --out "$WORK/results.h5" --ntasks 3 --time 00:10:00 --drain-seconds 60 \
  --launcher mpirun)
note "submitted job $job"

done_tasks() { "$TTLSIM" campaign status results.h5 --json 2>/dev/null | $PY -c 'import json,sys; print(json.load(sys.stdin)["done"])' 2>/dev/null || echo 0; }
t0=$SECONDS
while [ "$(done_tasks)" -lt 6 ]; do
  [ $((SECONDS - t0)) -lt 120 ] || fail "no progress of job $job: $(job_state "$job")"
  sleep 0.5
done
done_at_cancel=$(done_tasks)
scancel "$job"
note "cancelled job $job with $done_at_cancel of 32 tasks done"
wait_chain_end results.h5 60
[ "$(job_state "$job")" = CANCELLED ] || fail "job $job is $(job_state "$job") after scancel"
[ "$(job_ids results.h5 | wc -l)" = 1 ] || fail "a cancelled job queued a successor: $(job_ids results.h5)"
[ "$(done_tasks)" -lt 32 ] || fail "the campaign finished before the cancel took effect; nothing left to resume"

job2=$("$TTLSIM" slurm submit cancel.toml --out "$WORK/results.h5" --ntasks 3 --time 00:10:00 --drain-seconds 60 \
  --launcher mpirun --resume)
note "resubmitted with --resume: job $job2"
wait_chain_end results.h5 180
wait_reference ref.h5
grep -q "campaign complete" "results.h5.slurm/job-$job2.out" || fail "job $job2 did not complete the campaign"
"$TTLSIM" campaign status results.h5
# The cancel may interrupt one unit per worker (2 tasks each): at most 4 tasks are rerun.
compare results.h5 ref.h5 --max-reruns 4
