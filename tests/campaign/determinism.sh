#!/bin/bash
# Same campaign in one process, with 1 worker and with 2 workers: byte-equal result datasets.
source "$(dirname "$0")/common.sh"
write_spec spec.toml 3 0.0 ''
"$TTLSIM" campaign run spec.toml --out serial.h5 2> serial.log
mpi 2 campaign run spec.toml --out one.h5 2> one.log
mpi 3 campaign run spec.toml --out two.h5 2> two.log
"$TTLSIM" validate two.h5
compare serial.h5 one.h5
compare one.h5 two.h5
# The comparer is not vacuous: another campaign seed differs.
sed 's/^seed = 99/seed = 100/' spec.toml > other.toml
"$TTLSIM" campaign run other.toml --out other.h5 2> other.log
if compare one.h5 other.h5 > cmp.txt; then fail "different seeds compared equal"; fi
grep -q "tasks/c_true" cmp.txt && fail "c_true must not depend on the seed (equal-mode TTL)"
grep -q "tasks/estimators/ls/c_hat: differs" cmp.txt || fail "c_hat should differ between seeds"
# Two workers both worked.
$PY - <<PY
import h5py, numpy as np
w = h5py.File("two.h5")["tasks/worker"][()]
assert set(np.unique(w)) == {1, 2}, w
PY
echo PASS
