#!/bin/bash
# kill -9 of the whole job mid-campaign, then --resume: the final file equals an uninterrupted
# run's on every result dataset, and tasks finished before the kill were not recomputed.
source "$(dirname "$0")/common.sh"
write_spec spec.toml 4 0.25 ''   # 3 simulations × 4 seeds = 12 units of 0.25 s, 24 tasks
mpi 3 campaign run spec.toml --out ref.h5 2> ref.log

start_job run1.log 3 campaign run spec.toml --out r.h5
wait_done r.h5 6 60
signal_job KILL   # mpirun and every rank
wait_job 30 run1.log
BEFORE=$(done_count r.h5)
echo "killed with $BEFORE tasks done"
[ "$BEFORE" -lt 24 ] || fail "the campaign finished before the kill; make tasks slower"
"$TTLSIM" campaign status r.h5 | head -3
[ ! -e r.h5 ] || "$TTLSIM" validate r.h5

mpi 3 campaign run spec.toml --out r.h5 --resume 2> run2.log
"$TTLSIM" validate r.h5
compare ref.h5 r.h5
$PY - "$BEFORE" <<'PY'
import collections, json, sys
import h5py, numpy as np
before = int(sys.argv[1])
f = h5py.File("r.h5")
run, attempts, status = f["tasks/run"][()], f["tasks/attempts"][()], f["tasks/status"][()]
assert (status == 1).all(), status
# Tasks reported before the kill keep their run-1 record and were started exactly once.
assert (run == 1).sum() >= before, (run, before)
assert (attempts[run == 1] == 1).all(), attempts
# One task record per task in the journal: nothing finished was computed twice.
counts = collections.Counter(json.loads(l)["key"] for l in open("r.h5.journal") if '"type":"task"' in l)
assert len(counts) == 24 and max(counts.values()) == 1, counts
print(f"run-1 tasks {(run == 1).sum()}, run-2 tasks {(run == 2).sum()}, attempts {np.bincount(attempts)}")
assert f.attrs["runs"] == 2 and f.attrs["complete"] == 1
PY

# SIGTERM ends at once (no drain); --resume completes the campaign with equal results.
start_job term1.log 3 campaign run spec.toml --out t.h5
wait_done t.h5 4 60
kill -TERM "$JOB"   # mpirun forwards it to the ranks
wait_job 30 term1.log
[ "$RC" -ne 0 ] || fail "SIGTERM'd run exited 0"
grep -q "draining" term1.log && fail "SIGTERM must not drain"
mpi 3 campaign run spec.toml --out t.h5 --resume 2> term2.log
compare ref.h5 t.h5
grep -q '"fit"' t.h5.journal || fail "pipeline stage timings missing from the journal"
echo PASS
