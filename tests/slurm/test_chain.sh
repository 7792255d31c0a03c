#!/usr/bin/env bash
# Walltime draining and chained resume on a real (private) SLURM cluster: the first job's time
# limit is too short for the campaign, so SLURM's USR1 warning makes it drain and queue the next
# job with --resume; the chain completes the campaign, no task runs twice, and the results equal
# those of the same spec run without SLURM. Launcher: srun --mpi=pmix (the default).
source "$(dirname "$0")/lib.sh"
start_cluster
cd "$WORK" || exit 1

# 30 seeds × 2 DWS levels = 60 simulations of 4 s (two TTL levels each: 120 tasks): 240 s of work,
# 120 s with two workers. A 2-minute job gets USR1 60–120 s in (30 s lead, up to 60 s early),
# so it must drain with work left.
write_spec chain.toml chain 30 4 "1e-10, 2e-10"
start_reference chain.toml ref.h5
job=$("$TTLSIM" slurm submit chain.toml --out "$WORK/results.h5" --ntasks 3 --time 00:02:00 --drain-seconds 30 \
  --max-chain 4)
note "submitted job $job"
[ "$(job_ids results.h5)" = "$job" ] || fail "jobs list does not hold job $job"
"$TTLSIM" slurm jobs results.h5 | grep -q "job $job" || fail "slurm jobs does not list job $job"
t0=$SECONDS
until [ -f results.h5.journal ]; do [ $((SECONDS - t0)) -lt 60 ] || fail "job $job never started the runner"; sleep 0.5; done
sleep 1
"$TTLSIM" campaign status results.h5 | grep -q "job $job .*RUNNING" || fail "campaign status does not show job $job RUNNING"

wait_chain_end results.h5 380
wait_reference ref.h5
ids=$(job_ids results.h5)
n_jobs=$(echo "$ids" | wc -l)
note "chain: $(echo $ids) ($n_jobs jobs)"
first=$(echo "$ids" | head -n 1)
last=$(echo "$ids" | tail -n 1)
[ "$n_jobs" -ge 2 ] || fail "the first job did not drain and chain: $(cat results.h5.slurm/job-"$first".out)"
grep -q "USR1 (time limit near): draining" "results.h5.slurm/job-$first.out" || fail "job $first got no USR1"
grep -q "drained with tasks left: queued job" "results.h5.slurm/job-$first.out" || fail "job $first did not chain"
grep -q "campaign complete" "results.h5.slurm/job-$last.out" || fail "the last job $last did not complete the campaign"
for id in $ids; do
  st=$(job_state "$id")
  [ "$st" = COMPLETED ] || fail "job $id ended $st (drained jobs that chain and the final job end COMPLETED)"
done
"$TTLSIM" campaign status results.h5 | tee status.txt
grep -q "job $last" status.txt || fail "campaign status does not list the last job"
"$TTLSIM" validate results.h5 || fail "ttlsim validate rejects the chained results file"
compare results.h5 ref.h5
