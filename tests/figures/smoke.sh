#!/bin/bash
# Smoke test of the figure pipeline: every campaigns/paper/smoke/*.toml runs (two campaigns at a
# time, one process each: 2 cores) and `ttlsim orbits` exports a year of orbits; make_figures.py must
# build all 19 figures as non-empty PNG and PDF with their source index, skip (with a warning naming
# the producer) what a partial input lacks, and with --only fail (exit 1) naming the missing data's
# campaign; the reproduction report must fill every row from the smoke results.
set -u
TTLSIM=$1
SRC=$2
WORK=$3
PY=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$WORK" && mkdir -p "$WORK/figs" || fail "cannot create $WORK"
start=$(date +%s)
ls "$SRC"/campaigns/paper/smoke/*.toml | xargs -P2 -I{} bash -c \
  'n=$(basename {} .toml); "$0" -q campaign run {} --out "$1/$n.h5" > "$1/$n.log" 2>&1 || { echo "campaign $n failed:"; cat "$1/$n.log"; exit 255; }' \
  "$TTLSIM" "$WORK" || fail "a smoke campaign failed"
echo "campaigns: $(( $(date +%s) - start )) s"

# App. G: the orbit export over a year (daily samples, < 1 s).
"$TTLSIM" -q orbits --orbits esa-trailing --orbits keplerian --duration 3.15e7 --step 86400 --out "$WORK/orbits.h5" \
  || fail "ttlsim orbits failed"

for f in "$SRC"/campaigns/paper/smoke/*.toml; do
  n=$(basename "$f" .toml)
  "$TTLSIM" validate "$WORK/$n.h5" > /dev/null || fail "results of $n do not validate"
done

# The Python steps, on both cores: all figures in one process, the checks of skipping, --only and the
# report in another; their exit codes go to files and are checked below.
mf="$SRC/scripts/make_figures.py"
rep="$SRC/scripts/reproduction_report.py"
( "$PY" "$mf" "$WORK"/*.h5 --out "$WORK/figs" > "$WORK/make_figures.log" 2>&1; echo $? > "$WORK/main.rc" ) &
(
  # Without --only, figures lacking data are skipped with a warning naming their campaign (exit 0).
  "$PY" "$mf" "$WORK/maneuver-single.h5" --out "$WORK/partial" > "$WORK/partial.log" 2>&1; echo $? > "$WORK/partial.rc"
  # --only with missing data: exit 1, message names the missing data and the campaign.
  "$PY" "$mf" "$WORK/maneuver-single.h5" --out "$WORK/only" --only ttl-inference-result > "$WORK/only.log" 2>&1
  echo $? > "$WORK/only.rc"
  "$PY" "$mf" "$WORK/jitters.h5" --out "$WORK/only" --only no-such-figure > /dev/null 2>&1; echo $? > "$WORK/unknown.rc"
  # --only with the data present builds just that figure.
  "$PY" "$mf" "$WORK"/*.h5 --out "$WORK/only" --only tdi-output > /dev/null 2>&1; echo $? > "$WORK/only_ok.rc"
  "$PY" "$rep" "$WORK"/*.h5 > "$WORK/reproduction.md"; echo $? > "$WORK/report.rc"
  echo '{"σ_inst": "smoke explanation"}' > "$WORK/explain.json"
  "$PY" "$rep" "$WORK/inference.h5" --explain "$WORK/explain.json" > "$WORK/explained.md"; echo $? > "$WORK/explain.rc"
) &
wait
rc() { cat "$WORK/$1.rc" 2>/dev/null || echo missing; }

[ "$(rc main)" = 0 ] || { cat "$WORK/make_figures.log"; fail "make_figures.py exited $(rc main)"; }
cat "$WORK/make_figures.log"
# Every figure of the paper: the smoke campaigns and the orbit export provide data for all of them.
expected="jitters-state jitters-sensing tdi-output ttl-sub-simple filtering ttl-inference-result
  ttl-inference-result-no-dws ttl-inference-result-man ttl-rand-coeff ttl-full-man-rand-coeff
  ttl-level-dependence ttl-dws-dependence ttl-man-single-sc-combined ttl-full-man-dws-out
  ttl-full-man-subtract ttl-full-man-dur-amp-dependence ls-dws-correlations ls-correlations long-term-changes"
for name in $expected; do
  for ext in png pdf; do
    [ -s "$WORK/figs/$name.$ext" ] || fail "figure $name.$ext missing or empty"
  done
done
[ "$(ls "$WORK"/figs/*.png | wc -l)" -eq "$(echo $expected | wc -w)" ] || fail "unexpected figure count"
grep -q "^| \[long-term-changes\](long-term-changes.png) | fig:long-term-changes | orbit export" "$WORK/figs/README.md" \
  || fail "figs/README.md does not list the figures with their sources"

[ "$(rc partial)" = 0 ] || { cat "$WORK/partial.log"; fail "make_figures.py on one campaign exited $(rc partial)"; }
grep -q "skipped 'long-term-changes'.*ttlsim orbits" "$WORK/partial.log" || fail "skipped figure not listed with its producer"
grep -q "skipped 'ttl-inference-result'.*campaigns/paper/inference.toml" "$WORK/partial.log" \
  || fail "skipped figure not listed with its campaign"
[ -s "$WORK/partial/ttl-man-single-sc-combined.png" ] || fail "the figure with data was not built"

cat "$WORK/only.log"
[ "$(rc only)" = 1 ] || fail "--only with missing data exited $(rc only), expected 1"
grep -q "campaigns/paper/inference.toml" "$WORK/only.log" || fail "--only message does not name the campaign"
[ ! -e "$WORK/only/ttl-inference-result.png" ] || fail "--only drew a figure without data"
[ "$(rc unknown)" != 0 ] || fail "--only with an unknown name succeeded"
[ "$(rc only_ok)" = 0 ] || fail "--only tdi-output failed although its data exist"
[ -s "$WORK/only/tdi-output.png" ] || fail "--only tdi-output produced no PNG"

[ "$(rc report)" = 0 ] || fail "reproduction_report.py failed"
rows=$(grep -c '^| ' "$WORK/reproduction.md")
notrun=$(grep -c '| not run |' "$WORK/reproduction.md")
echo "reproduction table: $rows lines, $notrun not run"
[ "$rows" -ge 25 ] || fail "reproduction table has only $rows lines"
[ "$notrun" -eq 0 ] || { grep '| not run |' "$WORK/reproduction.md"; fail "rows not filled from the smoke results"; }
[ "$(rc explain)" = 0 ] || fail "reproduction_report.py --explain failed"
grep -q "^| σ_inst .*| smoke explanation |$" "$WORK/explained.md" || fail "--explain text not in the σ_inst row"
echo "figures smoke: $(( $(date +%s) - start )) s"
