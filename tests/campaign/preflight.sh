#!/bin/bash
# Fail before computing: every bad input below is refused with one error line, exit code 2, and
# no file created or changed — spec checks a pipeline makes at plan time, output paths, size
# limits, seeds, --config, command words, outputs over a campaign's results file, `psd --nperseg`
# and `slurm submit` options (checked with --dry-run, so no cluster is needed).
source "$(dirname "$0")/common.sh"
CASES=0
# expect_refused <text> <command...>: expect_fail 2 with exactly one line on stderr.
expect_refused() {
  expect_fail 2 "$@"
  [ "$(wc -l < err.txt)" -eq 1 ] || { cat err.txt; fail "'${*:2}' printed more than one line"; }
  CASES=$((CASES + 1))
}
write_spec good.toml 1 0.0 ''
"$TTLSIM" campaign run good.toml --out r.h5 2> good.log
"$TTLSIM" campaign status r.h5 | grep -qF "TEST DOUBLE" || fail "status does not say TEST DOUBLE"
"$TTLSIM" campaign status r.h5 --json | grep -qF '"test_double":true' || fail "status --json lacks test_double"
"$TTLSIM" campaign export r.h5 --csv | tail -1 | grep -qF "TEST DOUBLE" || fail "export does not say TEST DOUBLE"
"$TTLSIM" validate r.h5 | grep -qF "TEST DOUBLE" || fail "validate does not say TEST DOUBLE"
"$TTLSIM" campaign plan good.toml | grep -qF "TEST DOUBLE" || fail "plan does not say TEST DOUBLE"
printf '[campaign]\nname = "d"\nseed = 1\nseeds = 1\n' > default.toml
"$TTLSIM" campaign plan default.toml | grep -qF "pipeline 'lisa'" || fail "the default pipeline is not lisa"
mkdir in-the-way.h5.journal in-the-way2.h5.tmp folder.h5 good.toml.d
sed 's/^pipeline = "synthetic"/pipeline = "lisa"/; /^synthetic\./d; s/^duration = 3600.0/duration = 600.0/' \
  good.toml > lisa-short.toml
sed 's/^duration = 3600.0/duration = 3600.0\nmaneuver.duration = 4000.0/' good.toml > maneuver.toml
{ cat good.toml; for k in maneuver.amplitude tikhonov.lambda synthetic.samples synthetic.sleep; do
  printf '[[grid]]\nkey = "%s"\nlinspace = [30, 40, 65536]\n' "$k"; done; } > huge.toml
{ cat good.toml; printf '[[grid]]\nkey = "tikhonov.lambda"\nlinspace = [0, 1, 400000]\n'; } > large.toml
sed 's/^synthetic.sleep = 0.0/synthetic.sleep = 200.0/' good.toml > slow.toml
printf 'duration = 600.0\n' > short.toml
/usr/bin/python3 -c 'import h5py, numpy; h5py.File("series.h5", "w")["x"] = numpy.zeros(100)'
# Every file with its size and time, every folder: what a refused command must leave as it was.
snapshot() { find . -mindepth 1 \( -name out.txt -o -name err.txt -o -name '*.snap' \) -prune -o \
  \( -type f -printf '%p %s %T@\n' \) -o \( -type d -printf '%p/\n' \) | sort; }
snapshot > before.snap

# The pipeline's plan-time checks: the LISA filter needs more than 3000 s; the test double's
# maneuver must fit its run.
expect_refused "lisa-short.toml: scenario 0 {dws_noise=1e-10 ttl.level=0e+00}: key 'duration' = 600 s is too short" \
  "$TTLSIM" campaign plan lisa-short.toml
expect_refused "allowed: duration > filter.transient + 2 × filter.margin" \
  "$TTLSIM" campaign run lisa-short.toml --out new.h5
expect_refused "allowed: [0, duration = 3600 s]" "$TTLSIM" campaign plan maneuver.toml
expect_refused "key 'maneuver.duration' = 4000 s" "$TTLSIM" campaign run maneuver.toml --out new.h5

# Output paths.
expect_refused "--out '': must name the results file" "$TTLSIM" campaign run good.toml --out ''
expect_refused "--out folder.h5: is a directory" "$TTLSIM" campaign run good.toml --out folder.h5
expect_refused "in-the-way.h5.journal: is in the way of the campaign's journal (a directory" \
  "$TTLSIM" campaign run good.toml --out in-the-way.h5
expect_refused "in-the-way2.h5.tmp: is in the way of the campaign's results file being written" \
  "$TTLSIM" campaign run good.toml --out in-the-way2.h5

# Size: a grid of 2^64 points; 2·10^6 tasks (counted, not expanded); more memory than the machine.
expect_refused "huge.toml: key 'grid': scenarios × grid points × seeds exceeds 2^64 tasks" \
  "$TTLSIM" campaign plan huge.toml
expect_refused "exceeds 2^64 tasks" "$TTLSIM" campaign run huge.toml --out new.h5 --allow-large
"$TTLSIM" campaign plan large.toml > out.txt 2> err.txt || fail "plan of a large campaign failed"
grep -qF "2400000 tasks (scenarios × grid points × seeds) is above the limit of 1000000" err.txt || fail "no large warning"
grep -qF "2400000 tasks, not expanded" out.txt || fail "plan of a large campaign did not print its task count"
expect_refused "large.toml: a large campaign: 2400000 tasks" "$TTLSIM" campaign run large.toml --out new.h5
TTLSIM_NODE_MEMORY_BYTES=1000 "$TTLSIM" campaign plan good.toml 2> err.txt > /dev/null
grep -qF "estimated memory per worker" err.txt || fail "plan did not warn about memory"
TTLSIM_NODE_MEMORY_BYTES=1000 expect_refused "more than this machine's 1 kB" \
  "$TTLSIM" campaign run good.toml --out new.h5

# The command line.
expect_refused "--seed: '-1' is not allowed" "$TTLSIM" run --config short.toml --seed -1
expect_refused "'1.5' is not allowed: an integer in [0, 18446744073709551615]" "$TTLSIM" run --config short.toml --seed 1.5
expect_refused "'18446744073709551616' is not allowed" "$TTLSIM" run --config short.toml --campaign-seed 18446744073709551616
expect_refused "'.' is a directory, not a file" "$TTLSIM" run --config .
expect_refused "'.' is a directory, not a file" "$TTLSIM" simulate --config .
expect_refused "good.toml.d: is a directory, not a campaign spec" "$TTLSIM" campaign plan good.toml.d
expect_refused "unknown command 'campain' (did you mean 'campaign'?)" "$TTLSIM" campain run good.toml
expect_refused "ttlsim campaign: unknown command 'rnu' (did you mean 'run'?)" "$TTLSIM" campaign rnu good.toml
expect_refused "--out r.h5: is a campaign results file; refusing to overwrite it" "$TTLSIM" run --config short.toml --out r.h5
expect_refused "--out r.h5: is a campaign results file" "$TTLSIM" tdi series.h5 --out r.h5
expect_refused "FILE (written in place without --out) r.h5: is a campaign results file" "$TTLSIM" tdi r.h5
expect_refused "--nperseg 1000: longer than the 100 samples of dataset 'x' (allowed: 1..100)" \
  "$TTLSIM" psd series.h5 x --fs 1 --nperseg 1000

# slurm submit (checked before anything is written or queued; --dry-run needs no cluster).
expect_refused "--time '99999999999999999999-00:00:00': expected HH:MM:SS or D-HH:MM:SS" \
  "$TTLSIM" slurm submit good.toml --out s.h5 --time 99999999999999999999-00:00:00 --dry-run
expect_refused "--job-name 'a\nb': allowed: 1-64 letters" "$TTLSIM" slurm submit good.toml --out s.h5 --job-name $'a\nb' --dry-run
expect_refused "--time 00:02:00: shorter than the plan's longest work unit (200 s estimated)" \
  "$TTLSIM" slurm submit slow.toml --out s.h5 --time 00:02:00 --drain-seconds 30 --dry-run
expect_refused "--out '': must name the results file" "$TTLSIM" slurm submit good.toml --out '' --dry-run

snapshot > after.snap
diff before.snap after.snap || fail "a refused command created or changed a file"
echo "PASS: $CASES bad inputs refused"
