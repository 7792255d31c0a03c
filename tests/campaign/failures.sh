#!/bin/bash
# Failure isolation: a simulation that throws or diverges fails all its tasks with the message, an
# analysis that produces NaN fails only that task, an exceeded time budget fails the task, a
# first-attempt failure is retried; every other task completes. The budget failures are
# environment failures, so the campaign ends incomplete (exit 3).
source "$(dirname "$0")/common.sh"
cat > spec.toml <<'TOML'
[campaign]
name = "failures"
seed = 5
seeds = 2
pipeline = "synthetic"
retries = 1
time_budget = 0.3

[base]
synthetic.samples = 60

[[scenarios]]
synthetic.fail_simulate = "none"
[[scenarios]]
synthetic.fail_simulate = "throw"
[[scenarios]]
synthetic.fail_simulate = "diverge"
[[scenarios]]
synthetic.fail_simulate = "throw-first-attempt"
[[scenarios]]
synthetic.fail_analyse = "nan"
[[scenarios]]
synthetic.sleep = 1.0

[[grid]]
key = "ttl.level"
values = [0.0, 0.01]
TOML
set +e
mpi 3 campaign run spec.toml --out r.h5 2> run.log
rc=$?
set -e
[ "$rc" -eq 3 ] || { tail run.log; fail "exit $rc, expected 3 (time-budget failures are retried by --resume)"; }
"$TTLSIM" validate r.h5
"$TTLSIM" campaign status r.h5 > status.txt
cat status.txt
grep -q "simulate: synthetic simulate failure requested" status.txt || fail "throw message missing"
grep -q "simulate: synthetic state diverged" status.txt || fail "divergence message missing"
grep -q "analyse: non-finite result (ls c_hat)" status.txt || fail "NaN message missing"
grep -q "time budget of 0.3" status.txt || fail "time budget message missing"
$PY - <<'PY'
import h5py, numpy as np
f = h5py.File("r.h5")
status, scen, attempts = f["tasks/status"][()], f["tasks/scenario"][()], f["tasks/attempts"][()]
# Scenarios (explicit × 2 levels): 0,1 ok; 2,3 throw; 4,5 diverge; 6,7 retried; 8,9 NaN; 10,11 budget.
expect = {0: 1, 1: 1, 2: 2, 3: 2, 4: 2, 5: 2, 6: 1, 7: 1, 8: 2, 9: 2, 10: 2, 11: 2}
for s, st in expect.items():
    assert (status[scen == s] == st).all(), (s, status[scen == s])
assert (attempts[(scen == 6) | (scen == 7)] == 2).all(), attempts
assert (attempts[(scen == 2)] == 2).all(), attempts   # retries = 1: two attempts before failing
c = f["tasks/estimators/ls/c_hat"][()]
assert np.isnan(c[status == 2]).all() and np.isfinite(c[status == 1]).all()
assert (f["scenarios/n_failed"][()][[2, 3]] == 2).all()
print("failure isolation ok:", np.bincount(status))
PY
echo PASS
