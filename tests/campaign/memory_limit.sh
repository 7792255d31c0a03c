#!/bin/bash
# The scheduler starts no more units on a node than its memory holds by the plan's estimate: two
# workers on one node whose memory (TTLSIM_NODE_MEMORY_BYTES) holds one unit run the units one at
# a time, and every task still completes; with room for both the limit does not bind.
source "$(dirname "$0")/common.sh"
# synthetic.samples = 100000: 100000 × 25 × 8 B + 18 kB ≈ 20 MB per unit.
write_spec spec.toml 2 0.2 ''
sed -i 's/^synthetic.samples = 100/synthetic.samples = 100000/' spec.toml
"$TTLSIM" campaign plan spec.toml | grep -F "peak memory / worker: 20 MB" || fail "unexpected memory estimate"
mpirun --oversubscribe --bind-to none -x TTLSIM_NODE_MEMORY_BYTES=30e6 -np 3 "$TTLSIM" campaign run spec.toml \
  --out one.h5 2> one.log
grep -F "at most 1 unit(s) ran at once on one node" one.log || { cat one.log; fail "more than one unit ran at once"; }
[ "$(done_count one.h5)" = 12 ] || fail "not every task completed under the memory limit"
mpirun --oversubscribe --bind-to none -x TTLSIM_NODE_MEMORY_BYTES=1e12 -np 3 "$TTLSIM" campaign run spec.toml \
  --out two.h5 2> two.log
[ "$(done_count two.h5)" = 12 ] || fail "not every task completed"
compare one.h5 two.h5
echo PASS
