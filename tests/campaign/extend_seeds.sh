#!/bin/bash
# --resume with more seeds and one more grid point: only the new tasks run; the result equals a
# campaign run in one go with the final spec. Any other change is refused unless
# --force-new-version, and a result-affecting code change is refused as well.
source "$(dirname "$0")/common.sh"
write_spec small.toml 2 0.0 ''
write_spec big.toml 4 0.0 ''
sed -i 's/values = \[0.0, 0.023\]/values = [0.0, 0.023, 0.05]/' big.toml
"$TTLSIM" campaign run big.toml --out ref.h5 2> ref.log

"$TTLSIM" campaign run small.toml --out r.h5 2> r1.log
mpi 3 campaign run big.toml --out r.h5 --resume 2> r2.log
grep -q "(extend)" r2.log || fail "second run was not an extension"
compare ref.h5 r.h5
$PY - <<'PY'
import collections, json
import h5py
f = h5py.File("r.h5")
run, seed, scen = f["tasks/run"][()], f["tasks/seed_index"][()], f["tasks/scenario"][()]
level_new = [b"ttl.level=5e-02" in c for c in f["scenarios/canonical"][()]]
old = (seed < 2) & ~__import__("numpy").array(level_new)[scen]
assert (run[old] == 1).all() and (run[~old] == 2).all(), (run, old)
counts = collections.Counter(json.loads(l)["key"] for l in open("r.h5.journal") if '"type":"task"' in l)
assert len(counts) == len(run) and max(counts.values()) == 1
print(f"extension: {old.sum()} tasks kept from run 1, {(~old).sum()} computed in run 2")
PY

# Incompatible changes.
cp r.h5 keep.h5; cp r.h5.journal keep.journal
sed 's/duration = 3600.0/duration = 7200.0/' big.toml > changed.toml
expect_fail 2 "cannot resume: the new spec drops or changes" "$TTLSIM" campaign run changed.toml --out r.h5 --resume
sed 's/^seed = 99/seed = 98/' big.toml > reseeded.toml
expect_fail 2 "campaign settings other than seeds and scenarios changed" "$TTLSIM" campaign run reseeded.toml --out r.h5 --resume
TTLSIM_SYNTHETIC_VERSION=synthetic-2 expect_fail 2 "result-affecting code version changed" \
  "$TTLSIM" campaign run big.toml --out r.h5 --resume
cmp r.h5 keep.h5 && cmp r.h5.journal keep.journal || fail "a refused resume touched the results"
# Forced: recorded in the history; tasks whose keys still match are kept.
"$TTLSIM" campaign run changed.toml --out r.h5 --resume --force-new-version 2> forced.log
$PY - <<'PY'
import h5py
f = h5py.File("r.h5")
assert "force-new-version" in f.attrs["history"], f.attrs["history"]
assert (f["tasks/status"][()] == 1).all() and (f["tasks/run"][()] == 3).all()
print(f.attrs["history"])
PY
echo PASS
