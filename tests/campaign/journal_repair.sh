#!/bin/bash
# A torn last journal record (power loss, disk full, file-size limit) is cut off by the next run:
# resume, status, resume, status all succeed and the campaign completes. A file-size limit hit
# while running (ulimit -f: SIGXFSZ) ends the run with a message naming the journal (or the results
# file); resuming under the same limit fails the same way any number of times; with room again the
# campaign completes.
source "$(dirname "$0")/common.sh"
write_spec spec.toml 2 0.0 ''
"$TTLSIM" campaign run spec.toml --out ref.h5 2> ref.log

# Torn record: drain after some tasks, then cut the last task line in half (no newline).
"$TTLSIM" campaign run spec.toml --out r.h5 2> r1.log || true
$PY - <<'PY'
lines = open("r.h5.journal", "rb").read().split(b"\n")[:-1]
task = max(i for i, l in enumerate(lines) if b'"type":"task"' in l)
keep = lines[:task] + [lines[task][: len(lines[task]) // 2]]
open("r.h5.journal", "wb").write(b"\n".join(keep))  # torn: the last line has no newline
print(f"journal cut to {task} complete lines + half of a task record")
PY
"$TTLSIM" campaign status r.h5 > status1.txt
"$TTLSIM" campaign run spec.toml --out r.h5 --resume 2> r2.log
grep -q "cut off a torn last record" r2.log || { cat r2.log; fail "no repair message"; }
"$TTLSIM" campaign status r.h5 > status2.txt
"$TTLSIM" campaign run spec.toml --out r.h5 --resume 2> r3.log
"$TTLSIM" campaign status r.h5 > status3.txt
grep -q "done 12/12" status3.txt || { cat status3.txt; fail "resumed campaign is not complete"; }
compare ref.h5 r.h5
$PY - <<'PY'
for line in open("r.h5.journal", "rb").read().split(b"\n")[:-1]:
    __import__("json").loads(line)  # every line is a whole record
print("journal: every line parses")
PY

# File-size limit: one task per work unit (the grid is on a simulation key), so the journal
# outgrows 24 kB after some tasks. PMIx's shared-memory store would not start under the limit.
cat > big.toml <<'TOML'
[campaign]
name = "limit"
pipeline = "synthetic"
seed = 3
seeds = 4
[base]
estimators = ["ls"]
synthetic.samples = 60
[[grid]]
key = "dws_noise"
values = [1e-10, 2e-10, 3e-10, 4e-10, 5e-10, 6e-10]
TOML
export PMIX_MCA_gds=hash
set +e
(ulimit -f 24; exec "$TTLSIM" campaign run big.toml --out q.h5 2> q1.log)
rc1=$?
done1=$(done_count q.h5)
(ulimit -f 24; exec "$TTLSIM" campaign run big.toml --out q.h5 --resume 2> q2.log)
rc2=$?
set -e
echo "under the limit: run 1 exit $rc1 with $done1 tasks done, run 2 exit $rc2 with $(done_count q.h5) done"
[ "$done1" -gt 0 ] && [ "$done1" -lt 24 ] || fail "run 1 under the limit finished $done1 tasks, expected some"
for n in 1 2; do
  grep -q "q.h5.journal: journal write failed: File too large (the disk is full or a quota" "q$n.log" ||
    { cat "q$n.log"; fail "run $n under the size limit did not name the journal and the cause"; }
done
[ "$rc1" -eq 1 ] && [ "$rc2" -eq 1 ] || fail "runs under the size limit exited $rc1 and $rc2, expected 1"
"$TTLSIM" campaign status q.h5 > qstatus.txt
"$TTLSIM" campaign run big.toml --out q.h5 --resume 2> q3.log
"$TTLSIM" campaign run big.toml --out q.h5 --resume 2> q4.log
"$TTLSIM" campaign status q.h5 | grep -q "done 24/24" || fail "campaign not complete after the limit was lifted"
"$TTLSIM" campaign run big.toml --out qref.h5 2> qref.log
compare qref.h5 q.h5

# The limit hit by the results file (the journal fits): one line, exit 1, no crash; then resume.
set +e
(ulimit -f 100; exec "$TTLSIM" campaign run spec.toml --out w.h5 2> w1.log)  # journal 72 kB, file 141 kB
rc=$?
set -e
[ "$rc" -eq 1 ] || { cat w1.log; fail "results write under the size limit exited $rc, expected 1"; }
grep -q "w.h5.tmp: cannot write the results file: File too large (the disk is full" w1.log ||
  { cat w1.log; fail "no message for the results write"; }
"$TTLSIM" campaign run spec.toml --out w.h5 --resume 2> w2.log
compare ref.h5 w.h5
echo PASS
