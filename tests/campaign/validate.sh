#!/bin/bash
# `ttlsim validate` passes on a produced file and fails, naming the problem, on a file with a
# missing dataset, a wrong shape, a wrong dtype or wrong units (resealed: integrity.sh tests the seal).
source "$(dirname "$0")/common.sh"
write_spec spec.toml 2 0.0 ''
"$TTLSIM" campaign run spec.toml --out r.h5 2> run.log
"$TTLSIM" validate r.h5
$PY - <<'PY'
import shutil
import h5py, numpy as np
for name, edit in [
    ("missing", lambda f: f.__delitem__("tasks/estimators/ls/rms")),
    ("shape", lambda f: (f.__delitem__("tasks/c_true"), f.create_dataset("tasks/c_true", data=np.zeros((12, 23))),
                         f["tasks/c_true"].attrs.__setitem__("units", "m/rad"))),
    ("dtype", lambda f: (f.__delitem__("tasks/status"), f.create_dataset("tasks/status", data=np.zeros(12, "f8")),
                         f["tasks/status"].attrs.__setitem__("units", "1"))),
    ("units", lambda f: f["tasks/sigma_inst"].attrs.__setitem__("units", "rad")),
    ("attr", lambda f: f.attrs.__delitem__("spec_text")),
]:
    shutil.copy("r.h5", f"{name}.h5")
    with h5py.File(f"{name}.h5", "r+") as f:
        edit(f)
PY
# The edits are deliberate: reseal them, so that validate reaches the schema checks.
for name in missing shape dtype units attr; do $PY "$SRC/tests/campaign/reseal.py" "$name.h5"; done
expect_fail 2 "dataset 'tasks/estimators/ls/rms' is missing" "$TTLSIM" validate missing.h5
expect_fail 2 "dataset 'tasks/c_true' has shape (12, 23), expected (n_tasks=12, 24)" "$TTLSIM" validate shape.h5
expect_fail 2 "dataset 'tasks/status' has the wrong dtype (expected int64)" "$TTLSIM" validate dtype.h5
expect_fail 2 "dataset 'tasks/sigma_inst' has units 'rad', expected 'Hz'" "$TTLSIM" validate units.h5
expect_fail 2 "root attribute 'spec_text' is missing" "$TTLSIM" validate attr.h5
echo PASS
