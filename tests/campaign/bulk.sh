#!/bin/bash
# Bulk arrays (storage.spectra_seeds / timeseries_seeds): each worker writes its tasks' arrays into
# per-task files beside the results file; every requested array is stored exactly once, the
# contents are identical for 1 and 2 workers, they survive kill -9 + --resume, h5py reads them
# through the results file's links, and `validate` notices a missing bulk file.
source "$(dirname "$0")/common.sh"
STORAGE='
[storage]
spectra_seeds = 2
timeseries_seeds = 1'
write_spec spec.toml 3 0.0 "$STORAGE"          # 6 scenarios × 3 seeds = 18 tasks
"$TTLSIM" campaign run spec.toml --out serial.h5 2> serial.log
mpi 3 campaign run spec.toml --out two.h5 2> two.log
"$TTLSIM" validate two.h5
compare serial.h5 two.h5

check() {  # results_file: every requested array exactly once, contents checked independently
  mkdir -p elsewhere
  (cd elsewhere && $PY - "../$1" <<'PY'
import glob, json, os, sys
import h5py, numpy as np
path = sys.argv[1]
f = h5py.File(path, "r")
status, seed = f["tasks/status"][()], f["tasks/seed_index"][()]
keys = [k.decode() for k in f["tasks/task_key"][()]]
assert (status == 1).all(), status
ks, kt = f.attrs["spectra_seeds"], f.attrs["timeseries_seeds"]
assert (ks, kt) == (2, 1)
want_s = {str(i) for i in range(len(seed)) if seed[i] < ks}
want_t = {str(i) for i in range(len(seed)) if seed[i] < kt}
assert set(f["spectra"]) == want_s, sorted(f["spectra"])
assert set(f["timeseries"]) == want_t, sorted(f["timeseries"])
# One file per task that asked for anything, named by its task key; no leftovers.
files = sorted(os.path.basename(p) for p in glob.glob(path + ".bulk/*"))
assert files == sorted(keys[int(i)] + ".h5" for i in want_s), files
for i in want_s:
    g = f[f"spectra/{i}"]
    assert g.file.attrs["task_key"] == keys[int(i)]
    assert list(g) == ["synthetic"] and list(g["synthetic"]) == ["s0"]
    s = g["synthetic/s0"]
    assert s["f"].attrs["units"] == "Hz" and s["asd"].attrs["units"] == "Hz/sqrt(Hz)"
    assert s.attrs["window"] == "rectangular" and s.attrs["navg"] == 1
    assert s["f"].shape == s["asd"].shape == (51,), s["f"].shape   # 100 samples → 0…50
for i in want_t:
    t = f[f"timeseries/{i}/synthetic"]
    s0, y = t["s0"], t["y"]
    assert s0.shape == y.shape == (100,) and s0.attrs["units"] == "Hz"
    fs = s0.attrs["fs"]
    assert s0.attrs["t0"] == 0.0 and fs == 100 / 3600.0
    # The stored spectrum is the periodogram of the stored series (numpy's FFT, not the C++ DFT).
    x = s0[()]
    asd = np.sqrt(2 * np.abs(np.fft.rfft(x)) ** 2 / (fs * len(x)))
    sp = f[f"spectra/{i}/synthetic/s0"]
    np.testing.assert_allclose(sp["asd"][()], asd, rtol=1e-9, atol=1e-12 * asd.max())
    np.testing.assert_allclose(sp["f"][()], np.arange(51) * fs / 100, rtol=1e-15)
    # y = s0 + A·c: equal for TTL level 0, different otherwise.
    level0 = b"ttl.level=0e+00" in f["scenarios/canonical"][f["tasks/scenario"][int(i)]]
    assert (y[()] == x).all() == level0, (i, level0)
# The journal carries file names, not arrays.
for line in open(path + ".journal"):
    assert '"asd"' not in line and '"data"' not in line
print(f"{path}: {len(want_s)} spectra groups, {len(want_t)} time-series groups, {len(files)} bulk files")
PY
  )
}
check serial.h5
check two.h5
"$TTLSIM" validate two.h5   # from the results file's folder; check() read it from another one

# replay compares the bulk arrays too, through the links: a task with a spectrum and time series
# reproduces 302 more values (f and ASD 2 × 51, s0 and y 2 × 100) than a task without, and a stored
# ASD value changed in the last bit is named.
read -r TB TN < <($PY -c "import h5py; f=h5py.File('two.h5','r'); s=f['tasks/seed_index'][()]; print(min(int(k) for k in f['timeseries']), int((s >= 2).nonzero()[0][0]))")
replayed() { "$TTLSIM" campaign replay two.h5 "$1" | tee replay.txt >&2; sed -n 's/.*reproduces: \([0-9]*\) stored.*/\1/p' replay.txt; }
NB=$(replayed "$TB"); NN=$(replayed "$TN")
[ -n "$NB" ] && [ -n "$NN" ] && [ $((NB - NN)) -eq 302 ] || fail "replay compared $NB values with bulk arrays, $NN without"
$PY - two.h5 "$TB" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
name = f["tasks/bulk_file"][int(sys.argv[2])]
name = name.decode() if isinstance(name, bytes) else name
f.close()
with h5py.File(name, "r+") as b:
    d = b["spectra/synthetic/s0/asd"]
    d[3] = np.nextafter(d[3], np.inf)
PY
set +e; "$TTLSIM" campaign replay two.h5 "$TB" > out.txt 2> err.txt; rc=$?; set -e
[ "$rc" -eq 1 ] && grep -qF "spectra/$TB/synthetic/s0/asd[3]" out.txt || { cat out.txt err.txt; fail "replay missed a changed bulk value (exit $rc)"; }

# kill -9 mid-campaign, then --resume: the arrays equal an uninterrupted run's, each stored once.
write_spec slow.toml 3 1.0 "$STORAGE"  # 18 × 1 s on 2 workers: room for the status polls under load
mpi 3 campaign run slow.toml --out ref.h5 2> ref.log
start_job run1.log 3 campaign run slow.toml --out r.h5
wait_done r.h5 4 60
signal_job KILL
wait_job 30 run1.log
BEFORE=$(done_count r.h5)
echo "killed with $BEFORE of 18 tasks done"
[ "$BEFORE" -lt 18 ] || fail "the campaign finished before the kill; make tasks slower"
mpi 3 campaign run slow.toml --out r.h5 --resume 2> run2.log
"$TTLSIM" validate r.h5
compare ref.h5 r.h5
check r.h5

# A missing bulk file is a validation error naming the task and the link.
rm "$(ls two.h5.bulk/*.h5 | head -1)"
expect_fail 2 "does not resolve" "$TTLSIM" validate two.h5
echo PASS
