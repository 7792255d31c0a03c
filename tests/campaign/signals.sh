#!/bin/bash
# SIGTERM, SIGINT and SIGHUP stop a run at once with exit status 128+n and one line saying so;
# finished tasks stay in the journal and --resume completes the campaign with the results of an
# uninterrupted run. Under mpirun, signalled ranks make mpirun end with the same 128+n.
source "$(dirname "$0")/common.sh"
write_spec spec.toml 4 0.2 ''
"$TTLSIM" campaign run spec.toml --out ref.h5 2> ref.log

resume=""
for sig in TERM:143 INT:130 HUP:129; do
  name=${sig%:*} code=${sig#*:}
  "$TTLSIM" campaign run spec.toml --out r.h5 $resume 2> "run-$name.log" &
  pid=$!
  before=$(done_count r.h5)
  wait_done r.h5 $((before + 1)) 60
  kill "-$name" "$pid"
  wait_exit "$pid" 60 "run-$name.log"
  [ "$RC" -eq "$code" ] || { cat "run-$name.log"; fail "SIG$name: exit $RC, expected $code"; }
  grep -q "stopped by a signal; finished tasks are in the journal, --resume continues" "run-$name.log" ||
    fail "SIG$name: no message"
  echo "ok: SIG$name → exit $RC after $(done_count r.h5) done tasks"
  resume=--resume
done

start_job mpi.log 3 campaign run spec.toml --out r.h5 --resume
before=$(done_count r.h5)
wait_done r.h5 $((before + 1)) 60
pkill -TERM -P "$JOB"  # the ranks (children of mpirun), as srun or a batch system signals them
wait_job 60 mpi.log
[ "$RC" -eq 143 ] || { cat mpi.log; fail "mpirun with SIGTERM'd ranks exited $RC, expected 143"; }

"$TTLSIM" campaign run spec.toml --out r.h5 --resume 2> last.log
compare ref.h5 r.h5
echo PASS
