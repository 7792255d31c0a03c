#!/bin/bash
# Bad input → clear message, exit 2, existing results untouched: malformed TOML, unknown key,
# empty grid, unwritable output, an existing campaign without --resume, a locked results file.
source "$(dirname "$0")/common.sh"
write_spec good.toml 2 0.0 ''
"$TTLSIM" campaign run good.toml --out r.h5 2> good.log
cp r.h5 keep.h5; cp r.h5.journal keep.journal

printf '[campaign\nname = "x"\n' > malformed.toml
expect_fail 2 "malformed.toml:1:" "$TTLSIM" campaign run malformed.toml --out r.h5 --resume
expect_fail 2 "malformed TOML" "$TTLSIM" campaign plan malformed.toml
sed 's/^synthetic.samples = 100/synthetic.sampels = 100/' good.toml > unknown.toml
expect_fail 2 "unknown.toml:12:21: key 'base.synthetic.sampels': unknown scenario key" \
  "$TTLSIM" campaign run unknown.toml --out r.h5 --resume
sed 's/^values = \[0.0, 0.023\]/values = []/' good.toml > empty.toml
expect_fail 2 "empty grid axis" "$TTLSIM" campaign run empty.toml --out r.h5 --resume
sed 's/^seeds = 2/seeds = 0/' good.toml > noseeds.toml
expect_fail 2 "key 'campaign.seeds': = 0 is out of range" "$TTLSIM" campaign plan noseeds.toml
sed 's/^duration = 3600.0/duration = -1.0/' good.toml > negative.toml
expect_fail 2 "key 'base.duration': = -1e+00 is out of range (0e+00, inf] s" "$TTLSIM" campaign plan negative.toml
expect_fail 2 "does not exist" "$TTLSIM" campaign run good.toml --out /nonexistent/folder/r.h5
expect_fail 2 "cannot create the lock file" "$TTLSIM" campaign run good.toml --out /proc/r.h5
expect_fail 2 "results of a campaign already exist here" "$TTLSIM" campaign run good.toml --out r.h5
expect_fail 2 "cannot read the campaign spec" "$TTLSIM" campaign run missing.toml --out new.h5
# Under mpirun too: rank 0's verdict stops every rank with the same exit code.
expect_fail 2 "results of a campaign already exist here" mpi 3 campaign run good.toml --out r.h5

# A second run while the first holds the lock (flock(1) takes the same flock).
flock r.h5.lock sleep 3 &
HOLDER=$!
sleep 0.3
expect_fail 2 "another campaign run holds the lock" "$TTLSIM" campaign run good.toml --out r.h5 --resume
wait "$HOLDER"

cmp r.h5 keep.h5 || fail "bad input changed the results file"
cmp r.h5.journal keep.journal || fail "bad input changed the journal"
[ ! -e new.h5 ] && [ ! -e new.h5.journal ] || fail "a failed start left files behind"
echo PASS
