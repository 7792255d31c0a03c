#!/bin/bash
# The integrity seal of a results file: h5py recomputes the same seal; 4 flipped bytes in one
# dataset make validate exit 2 with one line naming it, and export and replay refuse the file;
# 20 flipped bytes anywhere: exit 2 with one line, never a crash; values the layout forbids
# (status codes, scenario indices) are named; schema v1 files (no seal) still validate.
source "$(dirname "$0")/common.sh"
RESEAL="$PY $SRC/tests/campaign/reseal.py"
write_spec spec.toml 2 0.0 ''
"$TTLSIM" campaign run spec.toml --out r.h5 2> run.log
"$TTLSIM" validate r.h5 | grep -q "integrity seal verified" || fail "no verified seal"
$RESEAL --check r.h5

$PY - <<'PY'
import random, shutil
import h5py
with h5py.File("r.h5") as f:
    offset = f["tasks/estimators/ls/rms"].id.get_offset()
data = bytearray(open("r.h5", "rb").read())
for k in range(4):
    data[offset + 8 + k] ^= 0x5A  # 4 bytes of task 1's rms
open("rms.h5", "wb").write(data)
clean = open("r.h5", "rb").read()
for trial in range(20):
    rnd = random.Random(trial)
    b = bytearray(clean)
    for _ in range(20):
        b[rnd.randrange(len(b))] ^= 1 << rnd.randrange(8)
    open(f"flip{trial}.h5", "wb").write(b)
# Values the layout forbids, resealed so that only the values are wrong.
for name, path, row, value in [("status", "tasks/status", 3, 7), ("scenario", "tasks/scenario", 0, 99)]:
    shutil.copy("r.h5", f"{name}.h5")
    with h5py.File(f"{name}.h5", "r+") as f:
        f[path][row] = value
# Schema v1: no user block, no tasks/failure_class.
with h5py.File("r.h5") as src, h5py.File("v1.h5", "w") as dst:
    for k in src:
        src.copy(k, dst)
    for k, v in src.attrs.items():
        dst.attrs[k] = v
    dst.attrs["schema_version"] = 1
    del dst["tasks/failure_class"]
# A v2 file whose seal was wiped.
b = bytearray(clean)
b[:512] = bytes(512)
open("wiped.h5", "wb").write(b)
PY
one_line() {  # the command's stderr is one line
  [ "$(wc -l < err.txt)" -eq 1 ] || { cat err.txt; fail "'$*' printed $(wc -l < err.txt) lines, expected 1"; }
}
expect_fail 2 "dataset 'tasks/estimators/ls/rms' does not match its SHA-256" "$TTLSIM" validate rms.h5
one_line
expect_fail 2 "dataset 'tasks/estimators/ls/rms' does not match" "$TTLSIM" campaign export rms.h5 --csv -o rms.csv
[ ! -e rms.csv ] || fail "export of a damaged file wrote rms.csv"
expect_fail 2 "dataset 'tasks/estimators/ls/rms' does not match" "$TTLSIM" campaign replay rms.h5 1
for trial in $(seq 0 19); do
  expect_fail 2 "flip$trial.h5: damaged" "$TTLSIM" validate "flip$trial.h5" > /dev/null
  one_line
done
echo "ok: 20 files with 20 flipped bytes each: exit 2, one line"
$RESEAL status.h5
$RESEAL scenario.h5
expect_fail 2 "dataset 'tasks/status' row 3 holds 7 (allowed: 0 pending, 1 done, 2 failed)" "$TTLSIM" validate status.h5
expect_fail 2 "dataset 'tasks/scenario' row 0 holds 99 (allowed: 0..5)" "$TTLSIM" validate scenario.h5
expect_fail 2 "neither HDF5's signature nor the integrity seal" "$TTLSIM" validate wiped.h5
"$TTLSIM" validate v1.h5 | grep -q "schema v1, no integrity seal" || fail "v1 file not accepted"
"$TTLSIM" campaign export v1.h5 --csv > v1.csv
echo PASS
