#!/bin/bash
# Failure classes and exit codes. Environment failures (a bulk-file write that fails, an expired
# time budget, std::bad_alloc) leave the campaign incomplete (exit 3) and --resume computes them
# once the environment is restored (exit 0); deterministic failures (the pipeline's errors) end a
# finished campaign with exit 4, --resume keeps them, --resume --retry-failed reruns them.
source "$(dirname "$0")/common.sh"
status_json() { "$TTLSIM" campaign status "$1" --json; }
field() { $PY -c "import json,sys; print(json.load(sys.stdin)['$1'])"; }
env_spec() {  # file time_budget
  cat > "$1" <<TOML
[campaign]
name = "environment"
pipeline = "synthetic"
seed = 8
seeds = 2
retries = 1
time_budget = $2
[storage]
spectra_seeds = 1
[base]
synthetic.samples = 60
[[scenarios]]
synthetic.sleep = 0.0
[[scenarios]]
synthetic.sleep = 1.0
TOML
}
env_spec fixed.toml 0
"$TTLSIM" campaign run fixed.toml --out ref.h5 2> ref.log

# A directory stands where each seed-0 task's bulk file goes (the names follow the task keys, which
# the reference run shows), so those tasks cannot write their spectra, and the budget is too short
# for scenario 1: 3 of 4 tasks fail for the environment, under mpirun with 2 workers.
env_spec budget.toml 0.3
mkdir r.h5.bulk
for f in ref.h5.bulk/*.h5; do mkdir "r.h5.bulk/$(basename "$f")"; done
set +e
mpi 3 campaign run budget.toml --out r.h5 2> run1.log
rc=$?
set -e
[ "$rc" -eq 3 ] || { tail run1.log; fail "environment failures exited $rc, expected 3"; }
status_json r.h5 > s1.json
[ "$(field failed_environment < s1.json)" -eq 3 ] || { cat s1.json; fail "expected 3 environment failures"; }
"$TTLSIM" campaign status r.h5 > s1.txt
grep -q "environment): analyse: bulk file write failed" s1.txt || { cat s1.txt; fail "bulk failure not shown"; }
grep -q "environment): simulate: time budget of 0.3" s1.txt || { cat s1.txt; fail "budget failure not shown"; }
# Still broken: a resume reruns them and fails again the same way.
set +e
mpi 3 campaign run budget.toml --out r.h5 --resume 2> run2.log
rc=$?
set -e
[ "$rc" -eq 3 ] || fail "second run exited $rc, expected 3"
# Restored (the directories removed, the budget raised): the resume computes them, exit 0.
rm -r r.h5.bulk
mpi 3 campaign run fixed.toml --out r.h5 --resume 2> run3.log
[ "$(status_json r.h5 | field done)" -eq 4 ] || fail "restored resume did not complete"
compare ref.h5 r.h5
"$TTLSIM" validate r.h5

# std::bad_alloc is an environment failure (exit 3, rerun by --resume); a thrown pipeline error
# is deterministic.
scenario_spec mixed.toml 9 synthetic.fail_analyse none throw bad_alloc
expect_fail 3 "2 environment-failed of 6 tasks" "$TTLSIM" campaign run mixed.toml --out m.h5
"$TTLSIM" campaign status m.h5 > m.txt
grep -q "deterministic): analyse: synthetic analyse failure requested" m.txt || { cat m.txt; fail "class missing"; }
grep -q "environment): analyse: std::bad_alloc" m.txt || { cat m.txt; fail "bad_alloc class missing"; }
expect_fail 3 "2 environment-failed" "$TTLSIM" campaign run mixed.toml --out m.h5 --resume
$PY - <<'PY'
import h5py
f = h5py.File("m.h5")
scen, attempts, cls = f["tasks/scenario"][()], f["tasks/attempts"][()], f["tasks/failure_class"][()]
assert (attempts[scen == 2] == 2).all() and (attempts[scen == 1] == 1).all(), attempts  # only bad_alloc reran
assert set(cls[scen == 1]) == {b"deterministic"} and set(cls[scen == 2]) == {b"environment"}, cls
print("resume reran the environment failures only:", attempts)
PY

# Deterministic failures only: exit 4; --resume keeps them; --retry-failed reruns them.
scenario_spec det.toml 10 synthetic.fail_simulate none diverge
expect_fail 4 "2 of 4 tasks failed deterministically" "$TTLSIM" campaign run det.toml --out d.h5
expect_fail 4 "failed deterministically" "$TTLSIM" campaign run det.toml --out d.h5 --resume
expect_fail 2 "--retry-failed requires --resume" "$TTLSIM" campaign run det.toml --out d2.h5 --retry-failed
expect_fail 4 "failed deterministically" "$TTLSIM" campaign run det.toml --out d.h5 --resume --retry-failed
$PY - <<'PY'
import h5py
f = h5py.File("d.h5")
scen, attempts, run = f["tasks/scenario"][()], f["tasks/attempts"][()], f["tasks/run"][()]
assert (run[scen == 1] == 3).all() and (attempts[scen == 1] == 2).all(), (run, attempts)  # rerun by run 3
assert (run[scen == 0] == 1).all() and (attempts[scen == 0] == 1).all(), (run, attempts)  # done: kept
print("--retry-failed reran the deterministic failures only:", run, attempts)
PY
# Journals of builds before the classes have none: their failed records are retried by --resume.
sed -i 's/"class":"deterministic",//' d.h5.journal
expect_fail 4 "failed deterministically" "$TTLSIM" campaign run det.toml --out d.h5 --resume
$PY -c 'import h5py; r = h5py.File("d.h5")["tasks/run"][()]; assert list(r) == [1, 1, 4, 4], r'
echo PASS
