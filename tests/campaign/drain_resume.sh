#!/bin/bash
# SIGUSR1 drains (no new work, running units finish, file closed valid, exit 3); --resume then
# completes the campaign with results equal to an uninterrupted run.
source "$(dirname "$0")/common.sh"
write_spec spec.toml 4 0.25 ''
"$TTLSIM" campaign run spec.toml --out ref.h5 2> ref.log

mpirun --oversubscribe --bind-to none -np 3 "$TTLSIM" campaign run spec.toml --out r.h5 2> run1.log &
JOB=$!
wait_done r.h5 4 60
kill -USR1 "$JOB"
wait_exit "$JOB" 60 run1.log
[ "$RC" -eq 3 ] || { cat run1.log; fail "drained run exited $RC, expected 3 (incomplete)"; }
grep -q "draining" run1.log || fail "no drain message"
"$TTLSIM" validate r.h5
$PY - <<'PY'
import h5py
f = h5py.File("r.h5")
s = f["tasks/status"][()]
assert f.attrs["complete"] == 0 and (s == 0).any() and (s == 1).any(), s
print(f"drained file: {(s == 1).sum()} done, {(s == 0).sum()} pending")
PY
# Serial drain as well (one process, no mpirun).
"$TTLSIM" campaign run spec.toml --out s.h5 2> s1.log &
SJOB=$!
wait_done s.h5 2 60
kill -USR1 "$SJOB"
wait_exit "$SJOB" 60 s1.log
[ "$RC" -eq 3 ] || fail "serial drained run exited $RC, expected 3"

mpi 3 campaign run spec.toml --out r.h5 --resume 2> run2.log
"$TTLSIM" campaign run spec.toml --out s.h5 --resume 2> s2.log
compare ref.h5 r.h5
compare ref.h5 s.h5
echo PASS
